#include <sgfpt/integrators/sundials_support.hpp>

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <utility>

namespace sgfpt::integrators::detail {
namespace {

// CVodeGetReturnFlagName / ERKStepGetReturnFlagName return a malloc'ed string we must free.
std::string take_c_string(char* s) {
  if (s == nullptr) return {};
  std::string result(s);
  std::free(s);
  return result;
}

std::string error_text(const std::string& function, int flag, const std::string& name,
                       const std::string& detail) {
  std::ostringstream out;
  out << function << " failed with flag " << flag;
  if (!name.empty()) out << " (" << name << ")";
  if (!detail.empty()) out << ": " << detail;
  return out.str();
}

using Code = IntegrationStatus::Code;

// Run-failure flags of CVode(); anything else negative is a programming error.
bool cvode_run_failure(int flag, Code& code) {
  switch (flag) {
    case CV_TOO_MUCH_WORK: code = Code::too_much_work; return true;
    case CV_TOO_MUCH_ACC: code = Code::too_much_accuracy; return true;
    case CV_ERR_FAILURE: code = Code::error_test_failure; return true;
    case CV_CONV_FAILURE: code = Code::convergence_failure; return true;
    case CV_LSETUP_FAIL:
    case CV_LSOLVE_FAIL:
    case CV_NLS_SETUP_FAIL:
    case CV_NLS_FAIL: code = Code::solver_failure; return true;
    case CV_RHSFUNC_FAIL:
    case CV_FIRST_RHSFUNC_ERR:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_UNREC_RHSFUNC_ERR: code = Code::rhs_failure; return true;
    default: return false;
  }
}

// Run-failure flags of ERKStepEvolve().
bool arkode_run_failure(int flag, Code& code) {
  switch (flag) {
    case ARK_TOO_MUCH_WORK: code = Code::too_much_work; return true;
    case ARK_TOO_MUCH_ACC: code = Code::too_much_accuracy; return true;
    case ARK_ERR_FAILURE: code = Code::error_test_failure; return true;
    case ARK_CONV_FAILURE: code = Code::convergence_failure; return true;
    case ARK_RHSFUNC_FAIL:
    case ARK_FIRST_RHSFUNC_ERR:
    case ARK_REPTD_RHSFUNC_ERR:
    case ARK_UNREC_RHSFUNC_ERR: code = Code::rhs_failure; return true;
    default: return false;
  }
}

}  // namespace

std::string flag_name(Module module, int flag) {
  switch (module) {
    case Module::cvode: return take_c_string(CVodeGetReturnFlagName(flag));
    case Module::arkode: return take_c_string(ERKStepGetReturnFlagName(flag));
    case Module::other: return {};
  }
  return {};
}

SundialsError::SundialsError(std::string function, int flag, const std::string& name,
                             const std::string& detail)
    : std::runtime_error(error_text(function, flag, name, detail)),
      function_(std::move(function)),
      flag_(flag) {}

void check(int flag, const char* function, Module module) {
  if (flag < 0) throw SundialsError(function, flag, flag_name(module, flag));
}

Context make_context() {
  SUNContext context = nullptr;
  check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
  return Context(check_created(context, "SUNContext_Create"));
}

Vector make_serial_vector(int n, SUNContext context) {
  Vector v(check_created(N_VNew_Serial(n, context), "N_VNew_Serial"));
  N_VConst(0.0, v.get());
  return v;
}

Matrix make_dense_matrix(int n, SUNContext context) {
  return Matrix(check_created(SUNDenseMatrix(n, n, context), "SUNDenseMatrix"));
}

LinearSolver make_dense_linear_solver(N_Vector y, SUNMatrix a, SUNContext context) {
  return LinearSolver(check_created(SUNLinSol_Dense(y, a, context), "SUNLinSol_Dense"));
}

NonlinearSolver make_fixed_point_solver(N_Vector y, SUNContext context) {
  // m = 0: plain fixed-point (functional) iteration, no Anderson acceleration.
  return NonlinearSolver(
      check_created(SUNNonlinSol_FixedPoint(y, 0, context), "SUNNonlinSol_FixedPoint"));
}

void copy_from(N_Vector v, const double* values) {
  std::copy_n(values, N_VGetLength(v), N_VGetArrayPointer(v));
}

void copy_to(N_Vector v, double* values) {
  std::copy_n(N_VGetArrayPointer(v), N_VGetLength(v), values);
}

SystemBridge::SystemBridge(OdeSystem& system) : system_(&system), n_(system.dimension()) {
  if (n_ < 1) throw std::invalid_argument("OdeSystem::dimension() must be at least 1");
}

int SystemBridge::rhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) noexcept {
  auto& self = *static_cast<SystemBridge*>(user_data);
  ++self.rhs_calls_;
  try {
    if (self.system_->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot))) return 0;
    self.refused_ = true;
  } catch (...) {
    self.pending_ = std::current_exception();
  }
  return -1;  // unrecoverable: SUNDIALS stops instead of retrying with a smaller step
}

int SystemBridge::jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user_data,
                           N_Vector, N_Vector, N_Vector) noexcept {
  auto& self = *static_cast<SystemBridge*>(user_data);
  try {
    SUNMatZero(jac);
    if (self.system_->jacobian(t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy),
                               SUNDenseMatrix_Data(jac)))
      return 0;
    self.refused_ = true;
  } catch (...) {
    self.pending_ = std::current_exception();
  }
  return -1;
}

void SystemBridge::error_handler(int error_code, const char* module, const char* function,
                                 char* message, void* user_data) noexcept {
  if (error_code >= 0) return;  // warnings (e.g. "t + h = t") are not errors: stay silent
  auto& self = *static_cast<SystemBridge*>(user_data);
  try {
    self.last_error_ = std::string(module ? module : "") + "::" + (function ? function : "") +
                       ": " + (message ? message : "");
  } catch (...) {
    // out of memory while keeping a message: the flag still reports the failure
  }
}

void SystemBridge::begin_call() noexcept {
  refused_ = false;
  pending_ = nullptr;
  last_error_.clear();
}

void SystemBridge::rethrow_pending() {
  if (pending_) std::rethrow_exception(std::exchange(pending_, nullptr));
}

IntegrationStatus failure_status(Module module, int flag, const char* function, double t,
                                 const SystemBridge& bridge) {
  Code code{};
  const bool run_failure = module == Module::cvode    ? cvode_run_failure(flag, code)
                           : module == Module::arkode ? arkode_run_failure(flag, code)
                                                      : false;
  const std::string name = flag_name(module, flag);
  if (!run_failure && !bridge.system_refused())
    throw SundialsError(function, flag, name, bridge.last_error());
  if (bridge.system_refused()) code = Code::rhs_failure;  // e.g. a refused Jacobian

  std::ostringstream out;
  out.precision(17);
  out << function << " stopped at t = " << t << ": " << to_string(code) << " (" << name << ")";
  if (bridge.system_refused())
    out << ": the ODE system could not evaluate its right-hand side or Jacobian";
  else if (!bridge.last_error().empty())
    out << ": " << bridge.last_error();
  return IntegrationStatus{code, t, out.str()};
}

}  // namespace sgfpt::integrators::detail
