// fmt's compiled part for the statically linked `sgfpt` (Debian ships libfmt only as a shared
// library, which would bring the shared libstdc++ back). format-inl.h holds the definitions the
// shared library is compiled from; the templates its headers declare `extern` (format.h) are
// instantiated here once, for char (the only character type sgfpt formats), with the locale
// ones, so that a locale-aware format would link too.
#include <fmt/format-inl.h>

FMT_BEGIN_NAMESPACE
namespace detail {
template FMT_API auto dragonbox::to_decimal(float x) noexcept -> dragonbox::decimal_fp<float>;
template FMT_API auto dragonbox::to_decimal(double x) noexcept -> dragonbox::decimal_fp<double>;
template FMT_API auto thousands_sep_impl(locale_ref) -> thousands_sep_result<char>;
template FMT_API auto decimal_point_impl(locale_ref) -> char;
template FMT_API locale_ref::locale_ref(const std::locale& loc);
template FMT_API auto locale_ref::get<std::locale>() const -> std::locale;
}  // namespace detail
FMT_END_NAMESPACE
