// The notched IM7/8552 beam of application/enf and application/mmb (not
// part of the library): 2-D plane strain, span 2L = 100 mm, four 0.75 mm
// 0 degree plies (arms of h = 1.5 mm), width b = 1 mm, a starter crack on
// the mid plane up to a0 = 30 mm, simply supported at the bottom corners,
// a mid-span load F_m = t (N) on top; its beam theory, and runs that stop
// once enough of the interface has failed.
#ifndef plyfrac_tests_notched_beam_h
#define plyfrac_tests_notched_beam_h

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "shipped_prm.h"
#include "statistics_file.h"
#include "tests.h"

namespace plyfrac_tests
{
  namespace notched_beam
  {
    /// IM7/8552 (MPa; N/mm for the fracture energies, the bilinear law's
    /// defaults) and the beam's dimensions (mm).
    constexpr double E11 = 171420., E22 = 9080., G13 = 5290., nu12 = 0.32;
    constexpr double G_Ic = 0.277, G_IIc = 0.788, bk_exponent = 1.634;
    constexpr double h = 1.5, b = 1., L = 50., a0 = 30.;

    /// Plane strain modulus along the fibres (MPa).
    inline double
    plane_strain_modulus()
    {
      return E11 / (1. - nu12 * nu12 * E22 / E11);
    }

    /// Wang and Williams' crack-tip correction factor chi (dimensionless):
    /// chi = sqrt(E11 / (11 G13) (3 - 2 (Gamma / (1 + Gamma))^2)), Gamma =
    /// 1.18 sqrt(E11 E22) / G13. Mode I crack a + chi h, mode II a + 0.42
    /// chi h.
    inline double
    chi()
    {
      const double Gamma = 1.18 * std::sqrt(E11 * E22) / G13;
      const double ratio = Gamma / (1. + Gamma);
      return std::sqrt(E11 / (11. * G13) * (3. - 2. * ratio * ratio));
    }

    inline double
    mode_I_crack(const double a)
    {
      return a + chi() * h;
    }

    inline double
    mode_II_crack(const double a)
    {
      return a + 0.42 * chi() * h;
    }

    /// Energy release rates (N/mm) of the arms' beam theory: a DCB with
    /// opening load P_I and an ENF with mid-span load P_II (N).
    inline double
    mode_I_energy(const double P_I, const double a)
    {
      const double ae = mode_I_crack(a);
      return 12. * P_I * P_I * ae * ae /
             (b * b * plane_strain_modulus() * h * h * h);
    }

    inline double
    mode_II_energy(const double P_II, const double a)
    {
      const double ae = mode_II_crack(a);
      return 9. * P_II * P_II * ae * ae /
             (16. * b * b * plane_strain_modulus() * h * h * h);
    }

    /// Benzeggagh-Kenane toughness (N/mm) at the mode mixity G_II / G.
    inline double
    toughness(const double mixity)
    {
      return G_Ic + (G_IIc - G_Ic) * std::pow(mixity, bk_exponent);
    }

    /// Load F_m (N) at which a crack of length @p a grows when the opening
    /// load is P_I = @p opening_ratio F_m (0: an ENF).
    inline double
    growth_load(const double a, const double opening_ratio)
    {
      const double GI  = mode_I_energy(opening_ratio, a);
      const double GII = mode_II_energy(1., a);
      return std::sqrt(toughness(GII / (GI + GII)) / (GI + GII));
    }

    /// Opening of a DCB's arm ends per unit opening load (mm/N).
    inline double
    dcb_compliance(const double a)
    {
      const double ae = mode_I_crack(a);
      return 8. * ae * ae * ae / (plane_strain_modulus() * b * h * h * h);
    }

    /// Mid-span deflection of an ENF per unit mid-span load (mm/N):
    /// bending with the crack-tip correction and Timoshenko shear (6/5).
    inline double
    enf_compliance(const double a)
    {
      const double ae = mode_II_crack(a);
      return (3. * ae * ae * ae + 2. * L * L * L) /
               (8. * plane_strain_modulus() * b * h * h * h) +
             3. * L / (10. * G13 * b * h);
    }

    /// Thrown by the recorder once enough of the interface has failed.
    struct EnoughCrack : std::exception
    {
      const char *
      what() const noexcept override
      {
        return "stopped: enough crack";
      }
    };

    /// Records every state; stops the run at @p stop_area (mm^2 failed).
    class CrackRecorder : public Recorder<2>
    {
    public:
      /// Every state also goes to @p statistics (statistics.csv).
      CrackRecorder(const double stop_area, io::OutputWriter<2> &statistics)
          : Recorder<2>(true)
          , stop_area(stop_area)
          , statistics(statistics)
      {}
      bool
      wants_report(const unsigned int step,
                   const double       t,
                   const bool         last) override
      {
        statistics.wants_report(step, t, last);
        return true;
      }
      void
      report(const solver::SolidModel<2> &model,
             const solver::StepReport<2> &r,
             const solver::VectorType    &u,
             const solver::VectorType    &v) override
      {
        Recorder<2>::report(model, r, u, v);
        statistics.report(model, r, u, v);
        if (r.delaminated_area >= stop_area)
          throw EnoughCrack();
      }
      void
      report_increment(const solver::SolidModel<2> &model,
                       const solver::StepReport<2> &r) override
      {
        Recorder<2>::report_increment(model, r);
        statistics.report_increment(model, r);
        if (r.delaminated_area >= stop_area)
          throw EnoughCrack();
      }

    private:
      double               stop_area;
      io::OutputWriter<2> &statistics;
    };

    /// Every state of the run of @p text until @p stop_area (mm^2) of the
    /// interface has failed; a run that stops before counts as a failure.
    /// The run's statistics.csv is written too, and checked to have the
    /// header's number of fields in every row.
    inline std::vector<solver::StepReport<2>>
    run_until(const std::string &text, const double stop_area)
    {
      solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
      model.setup();
      const std::filesystem::path folder =
        std::filesystem::temp_directory_path() /
        ("plyfrac_notched_beam_" + std::to_string(getpid()));
      const io::OutputParameters output = statistics_only_output(folder);
      std::ostringstream         terminal;
      std::string                stop;
      std::vector<solver::StepReport<2>> reports;
      {
        io::OutputWriter<2> writer(output, MPI_COMM_WORLD, terminal);
        CrackRecorder       recorder(stop_area, writer);
        stop    = run_static_until_stop(model, recorder);
        reports = recorder.reports;
      }
      if (stop != EnoughCrack().what())
        {
          std::cout << "the run stopped before " << stop_area
                    << " mm^2: " << stop << std::endl;
          ++failures();
        }
      check_statistics_rows(
        read_statistics((folder / "statistics.csv").string()));
      std::filesystem::remove_all(folder);
      return reports;
    }

    /// The mid-span load F_m = t (N).
    inline double
    load(const solver::StepReport<2> &r)
    {
      return r.time;
    }

    inline double
    peak_load(const std::vector<solver::StepReport<2>> &reports)
    {
      double peak = 0.;
      for (const auto &r : reports)
        peak = std::max(peak, load(r));
      return peak;
    }

    /// Mean load (N) of the rows whose failed area lies within 1.5 mm^2 of
    /// @p area (the load saw-tooths as the face points fail one by one).
    inline double
    mean_load_near(const std::vector<solver::StepReport<2>> &reports,
                   const double                              area)
    {
      double       sum = 0.;
      unsigned int n   = 0;
      for (const auto &r : reports)
        if (std::abs(r.delaminated_area - area) <= 1.5)
          {
            sum += load(r);
            ++n;
          }
      return n > 0 ? sum / n : 0.;
    }

    /// Load-point control: checks that the run never reports the same
    /// state twice in a row and ends each step at or past its nominal load
    /// point displacement (@p step mm per step) and less than one step past
    /// it; with @p snap_back, that it follows the snap-back (the load point
    /// moves back after the peak).
    inline void
    check_load_point_path(const std::vector<solver::StepReport<2>> &reports,
                          const double                              step,
                          const bool                                snap_back)
    {
      const double peak       = peak_load(reports);
      unsigned int peak_index = 0, repeated = 0;
      double       worst_end = 0.;
      bool         ends_ok   = true;
      for (unsigned int k = 0; k < reports.size(); ++k)
        {
          const auto &r = reports[k];
          if (load(r) == peak)
            peak_index = k;
          if (k > 0 && load(r) == load(reports[k - 1]) &&
              r.load_point_displacement ==
                reports[k - 1].load_point_displacement)
            ++repeated;
          if (r.increment == 0 && r.step > 0)
            {
              const double past = r.load_point_displacement - step * r.step;
              worst_end         = std::max(worst_end, past);
              ends_ok           = ends_ok && past > -1e-9;
            }
        }
      double least_after_peak = reports[peak_index].load_point_displacement;
      for (unsigned int k = peak_index; k < reports.size(); ++k)
        least_after_peak =
          std::min(least_after_peak, reports[k].load_point_displacement);
      if (snap_back)
        check("load-point control: after the peak the load point moves "
              "back (snap-back)",
              least_after_peak <
                reports[peak_index].load_point_displacement - 0.01);
      check("load-point control: no state reported twice in a row",
            repeated == 0);
      check("load-point control: every step ends at or past its nominal "
            "load point displacement and less than one step past it",
            ends_ok && worst_end < step);
    }
  } // namespace notched_beam
} // namespace plyfrac_tests

#endif
