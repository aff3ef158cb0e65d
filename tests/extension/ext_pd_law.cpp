// A test law in one file, registered by one line: computed torque with a PD term,
// Q = Ĥ (ddqN + kp e + kd ė) + ĥ, for any plant (its model seen through Model<N>).
#include <memory>
#include <string_view>
#include <utility>

#include <sgfpt/registry.hpp>

namespace {

struct PdParams {  // one type for every joint count
  double kp = 25.0;
  double kd = 10.0;
  void fields(sgfpt::FieldVisitor& v) {
    v.number("kp", kp, sgfpt::positive);
    v.number("kd", kd, sgfpt::positive);
  }
  bool operator==(const PdParams&) const = default;
};

template <int N>
class PdLaw final : public sgfpt::Law<N> {
 public:
  static constexpr std::string_view name = "test_pd";
  using Params = PdParams;

  PdLaw(const sgfpt::ExperimentConfig& c, std::unique_ptr<sgfpt::Model<N>> model)
      : p_(*c.controller.law_params.get<Params>()), model_(std::move(model)) {}

  sgfpt::LawColumns columns() const override {
    return {sgfpt::joint_columns("ddq{}_cmd", N), {}};
  }

  sgfpt::LawStatus step(long, const sgfpt::NominalSample<N>& n, const sgfpt::Vec<N>& q,
                        const sgfpt::Vec<N>& dq, const sgfpt::Vec<N>&, sgfpt::Vec<N>& Q,
                        double* before, double*) override {
    const sgfpt::Vec<N> cmd = n.ddq + p_.kp * (n.q - q) + p_.kd * (n.dq - dq);
    Q = model_->torque(q, dq, cmd);
    if (before != nullptr)  // null when this cycle's row is not written
      for (int j = 0; j < N; ++j) before[j] = cmd[j];
    return cmd.allFinite() ? sgfpt::LawStatus::ok : sgfpt::LawStatus::not_finite;
  }

 private:
  Params p_;
  std::unique_ptr<sgfpt::Model<N>> model_;
};

}  // namespace

SGFPT_REGISTER_LAW(PdLaw);
