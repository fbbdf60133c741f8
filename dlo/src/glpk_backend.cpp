// GLPK backend: primal simplex on the standard-form LP.
//
// The glp_prob outlives a solve so that the next model, if it keeps the
// rows and right-hand side and extends the previous columns (adaptive
// member adding), is solved by appending the new columns nonbasic at zero
// and re-running the simplex from the last basis, instead of from scratch.
//
// GLPK aborts the process on bad arguments (duplicate row indices, wrong
// bounds, ...), so every model is validated and its columns are cleaned
// (duplicates summed, zeros dropped) before any of it reaches GLPK.
#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "lp_backends.hpp"

namespace rampart::dlo {
namespace {

// Keeps GLPK's terminal output off (unless verbose) for one scope, and
// restores whatever the caller had.
class TermOutScope {
 public:
  explicit TermOutScope(bool verbose)
      : previous_(glp_term_out(verbose ? GLP_ON : GLP_OFF)) {}
  ~TermOutScope() { glp_term_out(previous_); }
  TermOutScope(const TermOutScope&) = delete;
  TermOutScope& operator=(const TermOutScope&) = delete;

 private:
  int previous_;
};

const char* glpk_return_name(int code) {
  switch (code) {
    case GLP_EBADB:
      return "invalid initial basis";
    case GLP_ESING:
      return "singular basis matrix";
    case GLP_ECOND:
      return "ill-conditioned basis matrix";
    case GLP_EBOUND:
      return "incorrect bounds";
    case GLP_EFAIL:
      return "solver failure";
    case GLP_EITLIM:
      return "iteration limit exceeded";
    case GLP_ETMLIM:
      return "time limit exceeded";
    case GLP_ENOPFS:
      return "no primal feasible solution (presolver)";
    case GLP_ENODFS:
      return "no dual feasible solution (presolver)";
    default:
      return "unknown return code";
  }
}

class GlpkSolver final : public LpSolver {
 public:
  GlpkSolver() = default;
  ~GlpkSolver() override { release(); }
  GlpkSolver(const GlpkSolver&) = delete;
  GlpkSolver& operator=(const GlpkSolver&) = delete;

  const char* name() const override { return "glpk"; }

  LpSolution solve(const LpModel& model, const LpOptions& options) override {
    const auto start = std::chrono::steady_clock::now();
    LpSolution s;
    Invalid why;
    if (!model.validate(&why)) {
      release();
      return refused_solution(LpCall::kInvalidModel, why, "");
    }
    TermOutScope quiet(options.verbose);
    const bool warm = extends_previous(model);
    if (warm) {
      append_columns(model, previous_columns_);
    } else {
      rebuild(model);
    }
    remember(model);
    s = run_simplex(model, options, warm);
    s.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    return s;
  }

 private:
  void release() {
    if (lp_ != nullptr) glp_delete_prob(lp_);
    lp_ = nullptr;
    previous_columns_ = 0;
    previous_rhs_.clear();
  }

  // Same rows and right-hand side, and the previous columns as a prefix.
  // The prefix is checked through sizes, costs, kinds and the last old
  // column only: a caller who rewrites earlier columns in place must use a
  // fresh solver.
  bool extends_previous(const LpModel& model) const {
    if (lp_ == nullptr || model.rows != previous_rows_ ||
        model.rhs != previous_rhs_)
      return false;
    const int n0 = previous_columns_;
    if (model.columns() < n0 || n0 == 0) return false;
    if (model.column_start[n0] != previous_nonzeros_) return false;
    for (int j = 0; j < n0; ++j)
      if (model.cost[j] != previous_cost_[j] ||
          model.free[j] != previous_free_[j])
        return false;
    const int last = n0 - 1;
    const int begin = model.column_start[last];
    const int end = model.column_start[n0];
    if (end - begin != static_cast<int>(previous_last_rows_.size()))
      return false;
    for (int k = begin; k < end; ++k)
      if (model.row_index[k] != previous_last_rows_[k - begin] ||
          model.value[k] != previous_last_values_[k - begin])
        return false;
    return true;
  }

  void remember(const LpModel& model) {
    previous_rows_ = model.rows;
    previous_rhs_ = model.rhs;
    previous_columns_ = model.columns();
    previous_nonzeros_ = model.column_start.back();
    previous_cost_ = model.cost;
    previous_free_ = model.free;
    previous_last_rows_.clear();
    previous_last_values_.clear();
    if (model.columns() > 0) {
      const int last = model.columns() - 1;
      previous_last_rows_.assign(
          model.row_index.begin() + model.column_start[last],
          model.row_index.end());
      previous_last_values_.assign(
          model.value.begin() + model.column_start[last], model.value.end());
    }
  }

  void rebuild(const LpModel& model) {
    if (lp_ != nullptr) glp_delete_prob(lp_);
    lp_ = glp_create_prob();
    glp_set_obj_dir(lp_, GLP_MIN);
    if (model.rows > 0) {
      glp_add_rows(lp_, model.rows);
      for (int i = 0; i < model.rows; ++i)
        glp_set_row_bnds(lp_, i + 1, GLP_FX, model.rhs[i], model.rhs[i]);
    }
    append_columns(model, 0);
    cold_basis_needed_ = true;
  }

  // Adds columns [first, model.columns()) to the GLPK problem. New columns
  // enter nonbasic at their lower bound (zero), so the current basis stays
  // a basis of the extended problem.
  void append_columns(const LpModel& model, int first) {
    const int count = model.columns() - first;
    if (count <= 0) return;
    const int base =
        glp_add_cols(lp_, count);  // 1-based index of the first new column
    // GLPK rejects (aborts on) duplicate row indices within a column, so
    // entries are accumulated per row; it drops zeros itself.
    std::vector<double> dense(static_cast<std::size_t>(model.rows) + 1, 0.0);
    std::vector<char> seen(static_cast<std::size_t>(model.rows) + 1, 0);
    std::vector<int> ind(1);
    std::vector<double> val(1);
    for (int j = first; j < model.columns(); ++j) {
      const int col = base + (j - first);
      glp_set_col_bnds(lp_, col, model.free[j] ? GLP_FR : GLP_LO, 0.0, 0.0);
      glp_set_obj_coef(lp_, col, model.cost[j]);
      ind.resize(1);
      val.resize(1);
      for (int k = model.column_start[j]; k < model.column_start[j + 1]; ++k) {
        const int row = model.row_index[k] + 1;
        if (!seen[row]) {
          seen[row] = 1;
          ind.push_back(row);
        }
        dense[row] += model.value[k];
      }
      for (std::size_t k = 1; k < ind.size(); ++k) {
        val.push_back(dense[ind[k]]);
        dense[ind[k]] = 0.0;
        seen[ind[k]] = 0;
      }
      const int len = static_cast<int>(ind.size()) - 1;
      if (len > 0) glp_set_mat_col(lp_, col, len, ind.data(), val.data());
    }
  }

  LpSolution run_simplex(const LpModel& model, const LpOptions& options,
                         bool warm) {
    LpSolution s;
    const int m = model.rows;
    const int n = model.columns();
    if (n == 0 || m == 0) return trivial(model);

    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = options.verbose ? GLP_MSG_ON : GLP_MSG_OFF;
    parm.meth = GLP_PRIMAL;
    parm.presolve = GLP_OFF;  // keeps (and returns) the basis on every outcome
    // GLPK's tolerances are its defaults (1e-7) at most; tighter ones only
    // down to 1e-9, below which the ratio tests become noise.
    const double tol = std::clamp(options.tolerance, 1e-9, 1e-7);
    parm.tol_bnd = tol;
    parm.tol_dj = tol;
    if (options.max_iterations > 0) parm.it_lim = options.max_iterations;
    if (options.time_limit > 0)
      parm.tm_lim = static_cast<int>(std::min(2e9, 1e3 * options.time_limit));

    glp_scale_prob(lp_, GLP_SF_AUTO);
    if (!warm || cold_basis_needed_) glp_adv_basis(lp_, 0);
    cold_basis_needed_ = false;

    const int iterations_before = glp_get_it_cnt(lp_);
    int code = glp_simplex(lp_, &parm);
    if (code == GLP_EBADB || code == GLP_ESING || code == GLP_ECOND) {
      // The kept basis went bad (singular after the update): start over
      // from a fresh crash basis once.
      glp_adv_basis(lp_, 0);
      code = glp_simplex(lp_, &parm);
    }
    s.iterations = glp_get_it_cnt(lp_) - iterations_before;

    if (code != 0 && code != GLP_EITLIM && code != GLP_ETMLIM) {
      s.termination = LpTermination::kNumericalFailure;
      s.message = std::string("glp_simplex: ") + glpk_return_name(code);
      cold_basis_needed_ = true;
      return s;
    }
    const int status = glp_get_status(lp_);
    if (code == GLP_ETMLIM) {
      s.termination = LpTermination::kIterationLimit;
      s.message = "simplex time limit reached after " +
                  std::to_string(s.iterations) + " iterations";
    } else if (code == GLP_EITLIM) {
      s.termination = LpTermination::kIterationLimit;
      s.message = "simplex iteration limit reached after " +
                  std::to_string(s.iterations);
    } else if (status == GLP_OPT) {
      s.termination = LpTermination::kOptimal;
      s.message = "optimal";
    } else if (status == GLP_NOFEAS || glp_get_prim_stat(lp_) == GLP_NOFEAS) {
      s.termination = LpTermination::kInfeasible;
      s.message = "primal infeasible";
    } else if (status == GLP_UNBND || glp_get_dual_stat(lp_) == GLP_NOFEAS) {
      s.termination = LpTermination::kUnbounded;
      s.message = "primal unbounded (dual infeasible)";
    } else {
      s.termination = LpTermination::kNumericalFailure;
      s.message =
          "simplex ended with solution status " + std::to_string(status);
    }

    // GLPK's row dual pi and column reduced cost d = c - A^T pi are, for a
    // minimisation, already the interface's y and z (checked against
    // A^T y + z = c in the tests).
    s.objective = glp_get_obj_val(lp_);
    s.x.resize(n);
    s.z.resize(n);
    s.y.resize(m);
    for (int j = 0; j < n; ++j) {
      s.x[j] = glp_get_col_prim(lp_, j + 1);
      s.z[j] = model.free[j] ? 0.0 : glp_get_col_dual(lp_, j + 1);
    }
    for (int i = 0; i < m; ++i) s.y[i] = glp_get_row_dual(lp_, i + 1);
    return s;
  }

  // GLPK's simplex wants at least one row and one column; the degenerate
  // shapes are answered here. No columns: feasible iff b = 0. No rows:
  // every cost must be zero on free columns and non-negative otherwise.
  static LpSolution trivial(const LpModel& model) {
    LpSolution s;
    const int n = model.columns();
    s.x.assign(n, 0.0);
    s.y.assign(model.rows, 0.0);
    s.z = model.cost;
    for (int j = 0; j < n; ++j)
      if (model.free[j]) s.z[j] = 0.0;
    bool feasible = true;
    for (double b : model.rhs) feasible = feasible && b == 0.0;
    bool bounded = true;
    if (model.rows == 0)
      for (int j = 0; j < n; ++j)
        bounded = bounded &&
                  (model.free[j] ? model.cost[j] == 0.0 : model.cost[j] >= 0.0);
    s.termination = !feasible  ? LpTermination::kInfeasible
                    : !bounded ? LpTermination::kUnbounded
                               : LpTermination::kOptimal;
    s.message = termination_name(s.termination);
    return s;
  }

  glp_prob* lp_ = nullptr;
  bool cold_basis_needed_ = true;
  int previous_rows_ = 0;
  int previous_columns_ = 0;
  int previous_nonzeros_ = 0;
  std::vector<double> previous_rhs_;
  std::vector<double> previous_cost_;
  std::vector<char> previous_free_;
  std::vector<int> previous_last_rows_;
  std::vector<double> previous_last_values_;
};

}  // namespace

std::unique_ptr<LpSolver> make_glpk_solver() {
  return std::make_unique<GlpkSolver>();
}

}  // namespace rampart::dlo
