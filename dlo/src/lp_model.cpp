#include <cmath>
#include <string>

#include "rampart/dlo/lp.hpp"

namespace rampart::dlo {

int LpModel::add_column(double c,
                        const std::vector<std::pair<int, double>>& entries,
                        bool is_free) {
  cost.push_back(c);
  free.push_back(is_free ? 1 : 0);
  for (const auto& [row, v] : entries) {
    row_index.push_back(row);
    value.push_back(v);
  }
  column_start.push_back(static_cast<int>(row_index.size()));
  return columns() - 1;
}

bool LpModel::validate(Invalid* why) const {
  const auto n = static_cast<std::size_t>(columns());
  if (rows < 0 || rhs.size() != static_cast<std::size_t>(rows))
    return refuse(why, "rhs",
                  "has " + std::to_string(rhs.size()) + " entries for " +
                      std::to_string(rows) + " rows");
  if (free.size() != n || column_start.size() != n + 1 ||
      column_start.front() != 0 ||
      static_cast<std::size_t>(column_start.back()) != row_index.size() ||
      row_index.size() != value.size())
    return refuse(why, "columns", "the column arrays disagree in size");
  for (std::size_t j = 0; j < n; ++j) {
    const std::string column = "column " + std::to_string(j);
    if (column_start[j] > column_start[j + 1])
      return refuse(why, column, "has a negative length");
    if (!std::isfinite(cost[j]))
      return refuse(why, column, cost[j], "the cost must be finite");
  }
  for (std::size_t k = 0; k < row_index.size(); ++k) {
    const std::string entry = "entry " + std::to_string(k);
    if (row_index[k] < 0 || row_index[k] >= rows)
      return refuse(why, entry,
                    "has row " + std::to_string(row_index[k]) +
                        " outside [0, " + std::to_string(rows) + ")");
    if (!std::isfinite(value[k]))
      return refuse(why, entry, value[k], "must be finite");
  }
  for (int i = 0; i < rows; ++i)
    if (!std::isfinite(rhs[i]))
      return refuse(why, "rhs of row " + std::to_string(i), rhs[i],
                    "must be finite");
  return true;
}

LpSolution refused_solution(LpCall call, const Invalid& why,
                            const std::string& who) {
  LpSolution s;
  s.call = call;
  s.invalid = why;
  s.termination = LpTermination::kNumericalFailure;
  s.message = who + (who.empty() ? "" : ": ") + "invalid " +
              (call == LpCall::kInvalidModel     ? "model"
               : call == LpCall::kInvalidProblem ? "problem"
                                                 : "options") +
              ": " + why.message();
  return s;
}

const char* call_name(LpCall call) {
  switch (call) {
    case LpCall::kSolved:
      return "solved";
    case LpCall::kInvalidModel:
      return "invalid_model";
    case LpCall::kInvalidProblem:
      return "invalid_problem";
    case LpCall::kInvalidOptions:
      return "invalid_options";
  }
  return "?";
}

const char* termination_name(LpTermination t) {
  switch (t) {
    case LpTermination::kOptimal:
      return "optimal";
    case LpTermination::kInfeasible:
      return "infeasible";
    case LpTermination::kUnbounded:
      return "unbounded";
    case LpTermination::kIterationLimit:
      return "iteration_limit";
    case LpTermination::kNumericalFailure:
      return "numerical_failure";
  }
  return "?";
}

}  // namespace rampart::dlo
