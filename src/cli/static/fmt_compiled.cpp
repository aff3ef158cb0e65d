// fmt's compiled part for the statically linked `sgfpt` (Debian ships libfmt only as a shared
// library, which would bring the shared libstdc++ back). format-inl.h holds the definitions the
// shared library is compiled from; the templates its headers declare `extern` (format.h) are
// instantiated here once, for char: the only character type sgfpt formats.
#include <fmt/format-inl.h>

FMT_BEGIN_NAMESPACE
namespace detail {
template FMT_API auto dragonbox::to_decimal(float x) noexcept -> dragonbox::decimal_fp<float>;
template FMT_API auto dragonbox::to_decimal(double x) noexcept -> dragonbox::decimal_fp<double>;
template FMT_API auto thousands_sep_impl(locale_ref) -> thousands_sep_result<char>;
template FMT_API auto decimal_point_impl(locale_ref) -> char;
}  // namespace detail
FMT_END_NAMESPACE
