// Sigmoid's constructor and special members, out of line (sigmoid.hpp).
#include <sgfpt/sigmoid/sigmoid.hpp>

namespace sgfpt {

Sigmoid::Sigmoid(const SigmoidConfig& config) {
  if (bind<AtanhTanh>(config, atanh_tanh_, Tag::atanh_tanh) ||
      bind<TanhGenerated>(config, tanh_generated_, Tag::tanh_generated) ||
      bind<Stretched>(config, stretched_, Tag::stretched) ||
      bind<Generated>(config, generated_, Tag::generated))
    return;
  entry_ = find_sigmoid(config.kind);
  if (entry_ == nullptr)
    throw std::invalid_argument("unknown sigmoid kind '" + config.kind + "'");
  config_ = std::make_shared<const SigmoidConfig>(config);
  params_ = entry_->params_of(config_->params);
  if (params_ == nullptr) throw std::logic_error(mismatch(config.kind));
  tag_ = Tag::registered;
}

Sigmoid::Sigmoid(const Sigmoid&) = default;
Sigmoid::Sigmoid(Sigmoid&&) noexcept = default;
Sigmoid& Sigmoid::operator=(const Sigmoid&) = default;
Sigmoid& Sigmoid::operator=(Sigmoid&&) noexcept = default;
Sigmoid::~Sigmoid() = default;

}  // namespace sgfpt
