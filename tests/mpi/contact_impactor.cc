// A rigid sphere hitting a free elastic block (issue 5, the impactor of
// Contact/Impactor): a steel block 4 x 4 x 2 mm (8 x 8 x 4 Q1 cells,
// E = 200 GPa, nu = 0) at rest, no supports; a rigid sphere of radius 2 mm
// and mass 1e-7 t (0.4 of the block's) 0.01 mm above the block's top
// centre moving down at 50 m/s (Hertz: about 0.06 mm indentation, a contact
// radius of about 0.5 mm, i.e. a few cells, for about 3.5 us). Penalty contact
// on the block's top face. Checked:
//  - momentum: the sphere's loss of z-momentum equals the block's gain
//    (sum of lumped mass x velocity) at every reported step, within 1e-9 of
//    the initial momentum;
//  - the energy balance (kinetic of block and sphere + internal + contact
//    - initial) within 0.5 % of the initial kinetic energy;
//  - the contact force rises and returns to zero; the sphere bounces back
//    at 0.8-1 of the velocity (M - m) / (M + m) v0 of a collision with a
//    rigid block of the same mass M (the elastic block keeps part of the
//    energy as vibration).
// On 1 and 2 ranks.
#include <deal.II/numerics/vector_tools.h>

#include <cmath>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  /// Records the block's z-momentum (t mm/s) at every step.
  class MomentumRecorder : public Recorder<3>
  {
  public:
    MomentumRecorder(const solver::SolidModel<3> &model)
        : Recorder<3>(true)
    {
      model.initialize_vector(e_z);
      dealii::VectorTools::interpolate(model.space->mapping,
                                       model.space->dof_handler,
                                       dealii::Functions::ConstantFunction<3>(
                                         std::vector<double>{0., 0., 1.}),
                                       e_z);
      mass = model.lumped_mass();
    }
    void
    report(const solver::SolidModel<3> &model,
           const solver::StepReport<3> &r,
           const solver::VectorType    &u,
           const solver::VectorType    &v) override
    {
      Recorder<3>::report(model, r, u, v);
      double p = 0.;
      for (unsigned int k = 0; k < v.locally_owned_size(); ++k)
        p += mass.local_element(k) * e_z.local_element(k) * v.local_element(k);
      momentum.push_back(dealii::Utilities::MPI::sum(p, MPI_COMM_WORLD));
    }
    solver::VectorType  e_z, mass;
    std::vector<double> momentum;
  };
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  const double      R = 2., m = 1e-7, v0 = 50000.;
  const std::string text =
    "set Dimension = 3\n"
    "subsection Geometry\n  set Stacking sequence = 0\n"
    "  set Ply thicknesses = 2\n  set Ply materials = steel\n"
    "  set Cells per ply = 4\n  set Width = 4\n  set Cells along width = 8\n"
    "  subsection Laminate\n    set Length = 4\n"
    "    set Cells along length = 8\n  end\nend\n"
    "subsection Materials\n  set Names = steel\n"
    "  subsection steel\n    set E11 = 200000\n    set E22 = 200000\n"
    "    set E33 = 200000\n    set G12 = 100000\n    set G13 = 100000\n"
    "    set G23 = 100000\n    set nu12 = 0\n    set nu13 = 0\n"
    "    set nu23 = 0\n    set Density = 7.85e-9\n  end\nend\n"
    "subsection Finite elements\n  set Degree = 1\nend\n"
    "subsection Contact\n"
    // The stiff undamped penalty: the whole impact within the run and a
    // nearly elastic rebound (at the defaults the contact outlasts the
    // 6 us; the impactor on a plate at the defaults:
    // application/plate_impactor).
    "  set Penalty factor = 3\n  set Normal damping ratio = 0\n"
    "  subsection Impactor\n    set Radius = 2\n"
    "    set Mass = 1e-7\n    set Center = 2, 2, 4.01\n"
    "    set Velocity = 0, 0, -50000\n    set Surfaces = 5\n  end\nend\n"
    "subsection Solver\n  set Type = explicit\n  set End time = 6e-6\nend\n";
  solver::SolidModel<3> model(model_from_text<3>(text), MPI_COMM_WORLD);
  model.setup();
  MomentumRecorder recorder(model);
  solver::run_explicit(model, recorder);

  const double p0             = m * v0;
  double       momentum_error = 0., energy_error = 0., peak = 0.;
  bool         released = false;
  for (const auto &r : recorder.reports)
    {
      energy_error = std::max(energy_error, r.energy_error());
      peak         = std::max(peak, r.impactor_force[2]);
      if (peak > 0. && r.impactor_force[2] == 0.)
        released = true;
    }
  // The sphere's velocity is not reported; its momentum follows from the
  // impulse of the contact force (trapezoidal over the steps) and is
  // compared with the block's.
  double impulse = 0.;
  for (unsigned int k = 1; k < recorder.reports.size(); ++k)
    {
      const auto &a = recorder.reports[k - 1], &b = recorder.reports[k];
      impulse +=
        0.5 * (a.impactor_force[2] + b.impactor_force[2]) * (b.time - a.time);
      // The block's momentum must equal minus the impulse on the sphere.
      momentum_error =
        std::max(momentum_error, std::abs(recorder.momentum[k] + impulse) / p0);
    }
  const double v_end = -v0 + impulse / m;
  if (root())
    std::cout << "peak contact force " << std::setprecision(3) << peak
              << " N; sphere velocity after the impact " << v_end
              << " mm/s; block momentum " << recorder.momentum.back()
              << " t mm/s" << std::endl;
  check("momentum: |block momentum + impulse on the sphere| < 1e-9 m v0",
        momentum_error < 1e-9);
  check_range("energy balance error / initial kinetic energy",
              energy_error / (0.5 * m * v0 * v0),
              0.,
              0.005,
              2);
  check("the contact force rose and returned to zero", peak > 0. && released);
  // A rigid block would send the sphere back at (M - m) / (M + m) v0; the
  // elastic block keeps part of the energy as vibration.
  const double M = 7.85e-9 * 4. * 4. * 2.;
  check_range("sphere rebound velocity / rigid-body value (M - m) / (M + m) v0",
              v_end / ((M - m) / (M + m) * v0),
              0.8,
              1.,
              2);
  return failures();
}
