// Ipopt backend: the LP handed to Ipopt as an NLP with a linear objective,
// linear equality constraints g(x) = A x = b and a zero Hessian.
//
// Ipopt is a general interior-point NLP solver, so it serves as an
// independent reference for the in-house interior point rather than as a
// production backend. It has no warm start here: every call solves from
// scratch.
#include <coin/IpStdCInterface.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "lp_backends.hpp"

namespace rampart::dlo {
namespace {

// Ipopt treats bounds beyond +/-1e19 (nlp_upper_bound_inf) as infinite.
constexpr double kInfinity = 2e19;

// What the callbacks see: the model and the iteration count reported by
// the intermediate callback.
struct Callbacks {
  const LpModel* model = nullptr;
  int iterations = 0;
};

const LpModel& model_of(UserDataPtr data) {
  return *static_cast<Callbacks*>(data)->model;
}

Bool eval_f(Index n, Number* x, Bool /*new_x*/, Number* obj, UserDataPtr data) {
  const LpModel& m = model_of(data);
  double f = 0.0;
  for (Index j = 0; j < n; ++j) f += m.cost[j] * x[j];
  *obj = f;
  return TRUE;
}

Bool eval_grad_f(Index n, Number* /*x*/, Bool /*new_x*/, Number* grad,
                 UserDataPtr data) {
  const LpModel& m = model_of(data);
  for (Index j = 0; j < n; ++j) grad[j] = m.cost[j];
  return TRUE;
}

Bool eval_g(Index n, Number* x, Bool /*new_x*/, Index rows, Number* g,
            UserDataPtr data) {
  const LpModel& m = model_of(data);
  for (Index i = 0; i < rows; ++i) g[i] = 0.0;
  for (Index j = 0; j < n; ++j)
    for (int k = m.column_start[j]; k < m.column_start[j + 1]; ++k)
      g[m.row_index[k]] += m.value[k] * x[j];
  return TRUE;
}

// The Jacobian is A in triplets, column by column (duplicates are summed
// by Ipopt).
Bool eval_jac_g(Index n, Number* /*x*/, Bool /*new_x*/, Index /*rows*/,
                Index /*nele_jac*/, Index* i_row, Index* j_col, Number* values,
                UserDataPtr data) {
  const LpModel& m = model_of(data);
  if (values == nullptr) {
    for (Index j = 0; j < n; ++j)
      for (int k = m.column_start[j]; k < m.column_start[j + 1]; ++k) {
        i_row[k] = m.row_index[k];
        j_col[k] = j;
      }
  } else {
    for (std::size_t k = 0; k < m.value.size(); ++k) values[k] = m.value[k];
  }
  return TRUE;
}

// Zero Hessian: no entries to report.
Bool eval_h(Index /*n*/, Number* /*x*/, Bool /*new_x*/, Number /*obj_factor*/,
            Index /*m*/, Number* /*lambda*/, Bool /*new_lambda*/,
            Index /*nele_hess*/, Index* /*i_row*/, Index* /*j_col*/,
            Number* /*values*/, UserDataPtr /*data*/) {
  return TRUE;
}

Bool intermediate(Index /*alg_mod*/, Index iter_count, Number /*obj_value*/,
                  Number /*inf_pr*/, Number /*inf_du*/, Number /*mu*/,
                  Number /*d_norm*/, Number /*regularization_size*/,
                  Number /*alpha_du*/, Number /*alpha_pr*/, Index /*ls_trials*/,
                  UserDataPtr data) {
  static_cast<Callbacks*>(data)->iterations = iter_count;
  return TRUE;
}

const char* status_name(ApplicationReturnStatus status) {
  switch (status) {
    case Solve_Succeeded:
      return "Solve_Succeeded";
    case Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Diverging_Iterates:
      return "Diverging_Iterates";
    case User_Requested_Stop:
      return "User_Requested_Stop";
    case Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Restoration_Failed:
      return "Restoration_Failed";
    case Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Invalid_Option:
      return "Invalid_Option";
    case Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Insufficient_Memory:
      return "Insufficient_Memory";
    case Internal_Error:
      return "Internal_Error";
  }
  return "unknown status";
}

// Ipopt 3.11's C interface takes option names and values as char*.
void set_option(IpoptProblem p, const char* key, const char* value) {
  AddIpoptStrOption(p, const_cast<char*>(key), const_cast<char*>(value));
}
void set_option(IpoptProblem p, const char* key, double value) {
  AddIpoptNumOption(p, const_cast<char*>(key), value);
}
void set_option(IpoptProblem p, const char* key, int value) {
  AddIpoptIntOption(p, const_cast<char*>(key), value);
}

class IpoptProblemHandle {
 public:
  explicit IpoptProblemHandle(IpoptProblem p) : p_(p) {}
  ~IpoptProblemHandle() {
    if (p_ != nullptr) FreeIpoptProblem(p_);
  }
  IpoptProblemHandle(const IpoptProblemHandle&) = delete;
  IpoptProblemHandle& operator=(const IpoptProblemHandle&) = delete;
  IpoptProblem get() const { return p_; }

 private:
  IpoptProblem p_;
};

class IpoptSolver final : public LpSolver {
 public:
  const char* name() const override { return "ipopt"; }

  LpSolution solve(const LpModel& model, const LpOptions& options) override {
    const auto start = std::chrono::steady_clock::now();
    LpSolution s = run(model, options);
    s.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    return s;
  }

 private:
  static LpSolution run(const LpModel& model, const LpOptions& options) {
    Invalid why;
    if (!model.validate(&why))
      return refused_solution(LpCall::kInvalidModel, why, "");
    LpSolution s;
    const int n = model.columns();
    const int m = model.rows;
    if (n == 0) {
      // Nothing for Ipopt to optimise: feasible iff b = 0.
      bool feasible = true;
      for (double b : model.rhs) feasible = feasible && b == 0.0;
      s.termination =
          feasible ? LpTermination::kOptimal : LpTermination::kInfeasible;
      s.message = feasible ? "no columns, b = 0" : "no columns, b != 0";
      s.y.assign(m, 0.0);
      return s;
    }
    std::vector<double> x_lower(n), x_upper(n, kInfinity);
    for (int j = 0; j < n; ++j) x_lower[j] = model.free[j] ? -kInfinity : 0.0;
    std::vector<double> g_bounds = model.rhs;
    IpoptProblemHandle problem(CreateIpoptProblem(
        n, x_lower.data(), x_upper.data(), m, g_bounds.data(), g_bounds.data(),
        static_cast<Index>(model.value.size()), 0, 0, &eval_f, &eval_g,
        &eval_grad_f, &eval_jac_g, &eval_h));
    if (problem.get() == nullptr) {
      s.termination = LpTermination::kNumericalFailure;
      s.message = "CreateIpoptProblem failed";
      return s;
    }
    IpoptProblem p = problem.get();
    // An ipopt.opt in the working directory would otherwise override the
    // options below.
    set_option(p, "option_file_name", "");
    set_option(p, "sb", "yes");
    set_option(p, "print_level", options.verbose ? 5 : 0);
    set_option(p, "hessian_constant", "yes");
    set_option(p, "jac_c_constant", "yes");
    set_option(p, "jac_d_constant", "yes");
    // Mehrotra's predictor-corrector (mehrotra_algorithm) accepts every
    // trial step and so never enters the restoration phase: on an
    // infeasible LP it ran into the iteration limit instead of reporting
    // infeasibility, so the default filter line search is kept.
    // No bound relaxation: the default (1e-8) lets x_j reach -1e-8 and
    // costs that much in primal feasibility once x is projected back.
    set_option(p, "bound_relax_factor", 0.0);
    set_option(p, "tol", options.tolerance);
    // Ipopt's "acceptable" stop (default after 15 iterates within 1e-6)
    // would end a solve short of the requested tolerance.
    set_option(p, "acceptable_iter", 0);
    // Ipopt's own tolerance is on a scaled, averaged error; its absolute
    // parts default to loose values (1e-4 and 1) that let a DLO LP stop
    // 1e-5 short in the objective. Hold each part to the tolerance in the
    // units of the data: residuals of A x = b in those of b, of the dual
    // in those of c, and complementarity per variable, so that the whole
    // duality gap (n of them) stays within tolerance x |c| |b|.
    double c_scale = 1.0, b_scale = 1.0;
    for (double c : model.cost) c_scale = std::max(c_scale, std::abs(c));
    for (double b : model.rhs) b_scale = std::max(b_scale, std::abs(b));
    const double n_columns =
        std::max(1.0, static_cast<double>(model.columns()));
    set_option(p, "constr_viol_tol", options.tolerance * b_scale);
    set_option(p, "dual_inf_tol", options.tolerance * c_scale);
    set_option(p, "compl_inf_tol",
               options.tolerance * c_scale * b_scale / n_columns);
    if (options.max_iterations > 0)
      set_option(p, "max_iter", options.max_iterations);
    if (options.time_limit > 0)
      set_option(p, "max_cpu_time", options.time_limit);
    SetIntermediateCallback(p, &intermediate);

    Callbacks data;
    data.model = &model;
    s.x.assign(n, 0.0);
    std::vector<double> g(m), mult_g(m), mult_x_lower(n), mult_x_upper(n);
    double objective = 0.0;
    const ApplicationReturnStatus status =
        IpoptSolve(p, s.x.data(), g.data(), &objective, mult_g.data(),
                   mult_x_lower.data(), mult_x_upper.data(), &data);
    s.iterations = data.iterations;
    s.objective = objective;
    s.message = status_name(status);
    switch (status) {
      case Solve_Succeeded:
      case Solved_To_Acceptable_Level:
        s.termination = LpTermination::kOptimal;
        break;
      case Infeasible_Problem_Detected:
        s.termination = LpTermination::kInfeasible;
        break;
      case Diverging_Iterates:
        s.termination = LpTermination::kUnbounded;
        break;
      case Maximum_CpuTime_Exceeded:
      case Maximum_Iterations_Exceeded:
        s.termination = LpTermination::kIterationLimit;
        break;
      default:
        s.termination = LpTermination::kNumericalFailure;
        break;
    }
    // Ipopt's Lagrangian is f + g^T lambda - z_L^T x, so stationarity reads
    // c + A^T lambda - z_L = 0: y = -lambda, z = z_L (checked against
    // A^T y + z = c in the tests).
    s.y.resize(m);
    for (int i = 0; i < m; ++i) s.y[i] = -mult_g[i];
    s.z.resize(n);
    for (int j = 0; j < n; ++j) s.z[j] = model.free[j] ? 0.0 : mult_x_lower[j];
    return s;
  }
};

}  // namespace

std::unique_ptr<LpSolver> make_ipopt_solver() {
  return std::make_unique<IpoptSolver>();
}

}  // namespace rampart::dlo
