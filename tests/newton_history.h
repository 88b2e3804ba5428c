#ifndef plyfrac_tests_newton_history_h
#define plyfrac_tests_newton_history_h

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "tests.h"

namespace plyfrac_tests
{
  /// What a static run's Newton history is compared by: the residuals of
  /// every report, the peak reaction (N), the last internal energy (mJ).
  template <int dim>
  struct NewtonHistory
  {
    std::vector<std::vector<double>> residuals;
    double                           peak = 0., energy = 0.;
    solver::StaticSummary            summary;
  };

  /// The static run of @p text; the peak is of the reactions' component
  /// @p load_component.
  template <int dim>
  NewtonHistory<dim>
  run_newton_history(const std::string &text, const unsigned int load_component)
  {
    solver::SolidModel<dim> model(model_from_text<dim>(text), MPI_COMM_WORLD);
    model.setup();
    Recorder<dim>      recorder(true);
    NewtonHistory<dim> history;
    history.summary = solver::run_static(model, recorder);
    for (const auto &r : recorder.reports)
      {
        history.residuals.push_back(r.newton_residuals);
        history.energy = r.internal_energy;
        for (const auto &[id, force] : r.reactions)
          history.peak =
            std::max(history.peak, std::abs(force[load_component]));
      }
    return history;
  }

  /// Whether @p a and @p b have the same Newton history (reports and
  /// iterations per report), and the largest residual difference in units
  /// of max(@p tolerance, 1e-6 |residual|) (<= 1: the same within the
  /// tolerance).
  template <int dim>
  std::pair<bool, double>
  residual_difference(const NewtonHistory<dim> &a,
                      const NewtonHistory<dim> &b,
                      const double              tolerance)
  {
    bool   same_counts = a.residuals.size() == b.residuals.size();
    double worst       = 0.;
    for (unsigned int k = 0; same_counts && k < a.residuals.size(); ++k)
      {
        same_counts = a.residuals[k].size() == b.residuals[k].size();
        for (unsigned int i = 0; same_counts && i < a.residuals[k].size(); ++i)
          worst =
            std::max(worst,
                     std::abs(a.residuals[k][i] - b.residuals[k][i]) /
                       std::max(tolerance, 1e-6 * std::abs(a.residuals[k][i])));
      }
    return {same_counts, worst};
  }
} // namespace plyfrac_tests

#endif
