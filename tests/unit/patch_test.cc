// Constant-strain patch test on distorted meshes (issue 2): a [0/90/0]
// cross-section (2-D plane stress and plane strain) and a [0/0/0] 3-D block,
// rollers on x = 0, y = 0 (and z = 0), u_x = eps0 L prescribed on x = L,
// interior vertices moved pseudo-randomly by 30 % of the cell size (ply
// interfaces stay flat). The exact solution is piecewise linear: eps_xx =
// eps0 everywhere, free lateral contraction, sigma_xx = eps0 / S_xx of each
// ply, every other stress zero. Q1 and Q2 must reproduce it to round-off:
// tolerance 1e-10 relative to sigma_xx.
#include <plyfrac/geometry/mesh_builder.h>
#include <plyfrac/material/frame_rotation.h>
#include <plyfrac/material/plane_reduction.h>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  const double eps0 = 1e-3, length = 4.;

  std::string
  case_text(const unsigned int dim,
            const std::string &assumption,
            const unsigned int degree)
  {
    const std::string stacking = (dim == 2 ? "0/90/0" : "0/0/0");
    return "set Dimension = " + std::to_string(dim) +
           "\nset Plane assumption = " + assumption +
           "\nsubsection Geometry\n  set Stacking sequence = " + stacking +
           "\n  set Ply thicknesses = 0.5, 1, 0.7\n  set Cells per ply = 3\n"
           "  set Width = 2\n  set Cells along width = 3\n"
           "  subsection Laminate\n    set Length = 4\n"
           "    set Cells along length = 6\n    set Distortion = 0.3\n"
           "  end\nend\nsubsection Finite elements\n  set Degree = " +
           std::to_string(degree) +
           "\nend\nsubsection Boundary conditions\n"
           "  set Symmetry = 0:x, " +
           (dim == 2 ? std::string("2:y") : std::string("2:y, 4:z")) +
           "\n  set Prescribed displacement = 1:x:0.004:constant\n"
           "end\n";
  }

} // namespace

template <int dim>
void
patch(const std::string &assumption, const unsigned int degree)
{
  const auto parameters =
    model_from_text<dim>(case_text(dim, assumption, degree));
  solver::SolidModel<dim> model(parameters, MPI_COMM_WORLD);
  model.setup();

  // A recorder that also keeps the cell fields of the last step.
  struct FieldRecorder : public Recorder<dim>
  {
    void
    report(const solver::SolidModel<dim> &m,
           const solver::StepReport<dim> &r,
           const solver::VectorType      &u,
           const solver::VectorType      &v) override
    {
      Recorder<dim>::report(m, r, u, v);
      fields = m.cell_fields(u);
    }
    solver::CellFields fields;
  } recorder;
  solver::run_static(model, recorder);

  double max_error = 0., max_sigma = 0.;
  for (const auto &cell : model.triangulation.active_cell_iterators())
    if (cell->is_locally_owned())
      {
        const unsigned int i = cell->active_cell_index();
        const auto        &ply =
          parameters.geometry.laminate.plies[cell->material_id()];
        const material::Matrix6 C = material::rotate_stiffness_to_global(
          parameters.materials[ply.material].elastic.stiffness(), [&]() {
            const auto      R = geometry::material_frame(parameters.geometry,
                                                    ply,
                                                    cell->center());
            Eigen::Matrix3d m;
            for (unsigned int a = 0; a < 3; ++a)
              for (unsigned int b = 0; b < 3; ++b)
                m(a, b) = R[a][b];
            return m;
          }());
        // Exact uniaxial stress of the ply: sigma_xx = eps0 / S_xx, with
        // S_xx of the 3-D compliance (plane stress and 3-D: lateral stresses
        // free) or of the plane-strain reduced compliance.
        double sigma_exact;
        if (parameters.assumption == material::PlaneAssumption::plane_strain)
          sigma_exact =
            eps0 /
            material::reduce_to_plane(C, parameters.assumption).inverse()(0, 0);
        else
          sigma_exact = eps0 / C.inverse()(0, 0);
        const auto &s = recorder.fields.stress[i];
        max_sigma     = std::max(max_sigma, std::abs(sigma_exact));
        max_error     = std::max(max_error, std::abs(s[0] - sigma_exact));
        for (const unsigned int k : {1u, 3u, 4u, 5u})
          max_error = std::max(max_error, std::abs(s[k]));
        if (parameters.assumption != material::PlaneAssumption::plane_strain)
          max_error = std::max(max_error, std::abs(s[2]));
      }
  max_error = dealii::Utilities::MPI::max(max_error, MPI_COMM_WORLD);
  max_sigma = dealii::Utilities::MPI::max(max_sigma, MPI_COMM_WORLD);
  const double relative = max_error / max_sigma;
  check(std::to_string(dim) + "-D " + assumption + " Q" +
          std::to_string(degree) +
          ": stress error below 1e-10 of sigma_xx on a distorted mesh",
        relative < 1e-10);
  // Reaction on x = L equals sigma_xx times the ply areas: checked through
  // the force balance of the two ends (x = 0 and x = L).
  const auto &r = recorder.reports.back().reactions;
  check(std::to_string(dim) + "-D " + assumption + " Q" +
          std::to_string(degree) + ": end reactions balance to 1e-10",
        std::abs(r.at(0)[0] + r.at(1)[0]) < 1e-10 * std::abs(r.at(1)[0]));
}

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const unsigned int degree : {1u, 2u})
    {
      patch<2>("plane stress", degree);
      patch<2>("plane strain", degree);
      patch<3>("plane stress", degree);
    }
  return failures();
}
