// Finite kinematics at the interlaminar faces (issue 21; doc/theory/
// kinematics.md, "Interlaminar laws"): the laws act in the co-rotated
// interface frame, so a rotated pair opens in mode I and slides in mode
// II. Each check against its reference:
//
// 1. A bonded ply pair ([0/0] T300/1034-C, every cell a discrete element,
//    Q1, 2-D plane strain and 3-D, penalty-bond law: Kn = 2e5, Ks = 1.54e5
//    N/mm^3) turned rigidly by 60 degrees (about z in 2-D, about (1, 2, 2)
//    in 3-D): every internal force below 1e-8 E11 mm^2. The upper ply then
//    also displaced by delta = 1e-4 mm (below onset) along the rotated
//    normal Q N, or along the rotated tangent Q T1: the resultant of the
//    internal forces on the upper ply is the interface force, which must
//    be Kn delta A along Q N (pure mode I) or Ks delta A along Q T1 (pure
//    mode II), magnitude and direction within 1e-9. Small strain splits
//    the jump with the reference normal instead: the angle its force makes
//    with the rotated direction is printed for contrast. Opened by 5e-4 mm
//    along Q N past onset (committed, softening), the process-zone
//    functional of crack-opening path following gives c . u = 5e-4 mm
//    within 1e-9 (the local jump turned back with the reference frame
//    instead of the current one would give cos 60 degrees of it).
// 2. The tangent action K(u) du against the central difference of the
//    internal force (h = 3e-8 of the field; its truncation error falls as
//    h^2: 1.2e-5, 1.3e-6, 1.2e-7 at 3e-7, 1e-7, 3e-8), relative difference
//    below 1e-6, at the rotated pair strained by a smooth field and opened past
//    onset (penalty-bond law softening from a committed softening state at
//    90 % of that opening: the frame's derivative enters),
//    and at a failed pair (Initial crack over the whole interface) pressed
//    together and slipping (contact and Coulomb slip in the current
//    frame).
// 3. The coarse 120 degree bend of tests.h (Hoffman plies with the seed's
//    softening, bilinear interlaminar law) under load-point control to
//    0.9 mm in 45 steps with finite kinematics: it runs through the peak;
//    the peak within 5 % of the small-strain one (the bend rotates little
//    before it); in the steps where the plies soften and whose residual
//    history shows an order (three residuals above 100 times the run's
//    round-off floor), the median Newton order is >= 1.8 and the lowest
//    is within 0.2 of the small-strain run's lowest (Newton's steps far
//    from the solution show lower orders in both).
// 4. Tied surfaces (Contact/Tied surfaces, two meshes that share no nodes,
//    2-D plane strain, Q1): the same pair as two blocks tied along
//    y = 1 mm, the lower one of 4 cells and the upper one of 3 (their
//    vertices meet only at the ends), all DE with the penalty-bond law on
//    the tie: turned rigidly by 60 degrees, every internal force below
//    1e-8 E11 mm^2; opened along Q N or slid along Q T1 by delta, the
//    resultant on the upper ply Kn delta A or Ks delta A within 1e-9
//    (small strain: the angle to it printed), and the process-zone
//    opening as in check 1. The patch test across a tie
//    with nested meshes (4 and 2 cells; FE, and all DE with intact faces):
//    a homogeneous F = Q U (60 degrees, a stretch U of order 1e-2) leaves
//    no force at any DoF off the outer boundary, tied DoFs included,
//    within 1e-10 of the largest force (the tie's flux is {P} N; the
//    small-strain flux C eps n would leave the difference to the bulk's
//    P N). The tangent action
//    against the central difference within 1e-6 for the FE tie (turned,
//    strained, with a jump) and the bonded tie opened past onset.
#include <deal.II/base/tensor.h>
#include <deal.II/fe/mapping.h>

#include <cmath>
#include <functional>

#include "../contact_blocks.h"
#include "../finite_kinematics.h"
#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  const double E11 = 146800.;

  /// Two 1 mm plies [0/0], 4 x 2 mm, Q1, every cell a DE, the law
  /// @p law; @p cracked: the whole interface starts failed.
  std::string
  pair_text(const unsigned int dim,
            const std::string &kinematics,
            const std::string &law,
            const bool         cracked)
  {
    return "set Dimension = " + std::to_string(dim) +
           "\nset Kinematics = " + kinematics +
           "\nset Plane assumption = plane strain\n"
           "subsection Geometry\n  set Stacking sequence = 0/0\n"
           "  set Ply thicknesses = 1\n  set Width = 2\n"
           "  set Cells along width = 1\n"
           "  subsection Laminate\n    set Length = 4\n"
           "    set Cells along length = 2\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Discrete elements\n  set Region = all\n"
           "  subsection Interlaminar\n    set Law = " +
           law + "\n" +
           (cracked ? (dim == 2 ? "    set Initial crack min = -1, -1\n"
                                  "    set Initial crack max = 10, 10\n"
                                : "    set Initial crack min = -1, -1, -1\n"
                                  "    set Initial crack max = 10, 10, 10\n")
                    : "") +
           "  end\nend\n";
  }

  /// Call @p action(dof, X, c, cell) for every DoF of every locally owned
  /// cell: its global index, its support point X (mm) and its vector
  /// component c.
  template <int dim, typename Action>
  void
  for_each_owned_dof(const solver::SolidModel<dim> &model, const Action &action)
  {
    std::vector<dealii::types::global_dof_index> dofs;
    for (const auto &cell : model.space->dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto &fe = cell->get_fe();
          dofs.resize(fe.n_dofs_per_cell());
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            action(dofs[i],
                   model.space->mapping[0].transform_unit_to_real_cell(
                     cell, fe.unit_support_point(i)),
                   fe.system_to_component_index(i).first,
                   cell);
        }
  }

  /// The field u = Q (X + delta d0 [X in the upper ply]) - X, set DoF by
  /// DoF at the support points of each cell (the jump is a step across
  /// the interface, which an interpolation could not give).
  template <int dim>
  void
  set_moved_pair(const solver::SolidModel<dim> &model,
                 const dealii::Tensor<2, dim>  &Q,
                 const dealii::Tensor<1, dim>  &offset,
                 solver::VectorType            &u)
  {
    u.zero_out_ghost_values();
    for_each_owned_dof(model,
                       [&](const dealii::types::global_dof_index dof,
                           const dealii::Point<dim>             &X,
                           const unsigned int                    c,
                           const auto                           &cell) {
                         dealii::Tensor<1, dim> moved = X;
                         if (cell->center()[dim - 1] > 1.)
                           moved += offset;
                         u(dof) = (Q * moved)[c] - X[c];
                       });
    u.update_ghost_values();
  }

  /// Sum over the upper ply's DoFs of the internal force @p f, per
  /// component (N), over all ranks.
  template <int dim>
  dealii::Tensor<1, dim>
  upper_ply_resultant(const solver::SolidModel<dim> &model,
                      const solver::VectorType      &f)
  {
    dealii::Tensor<1, dim> sum;
    for_each_owned_dof(model,
                       [&](const dealii::types::global_dof_index dof,
                           const dealii::Point<dim> &,
                           const unsigned int c,
                           const auto        &cell) {
                         if (cell->center()[dim - 1] > 1.)
                           sum[c] += f(dof);
                       });
    for (unsigned int d = 0; d < dim; ++d)
      sum[d] = dealii::Utilities::MPI::sum(sum[d], MPI_COMM_WORLD);
    return sum;
  }

  template <int dim>
  dealii::Tensor<2, dim>
  pair_rotation()
  {
    dealii::Tensor<1, 3> axis({1., 2., 2.});
    axis /= axis.norm();
    return rotation<dim>(M_PI / 3., axis);
  }

  /// Check 1, path following: the pair of @p model turned by @p Q and
  /// opened by delta = 5e-4 mm along Q N (past onset, committed twice so
  /// every point is softening): with finite kinematics the process-zone
  /// functional of crack-opening path following measures c . u = delta
  /// (the opening along its current direction) within 1e-9. (The law's
  /// local jump turned back with the reference frame would point along
  /// N, giving delta cos 60 degrees.)
  template <int dim>
  void
  check_zone_opening(solver::SolidModel<dim>      &model,
                     const dealii::Tensor<2, dim> &Q,
                     const dealii::Tensor<1, dim> &N,
                     const double                  area,
                     const bool                    finite,
                     const std::string            &name)
  {
    const double       delta = 5e-4;
    solver::VectorType u, f, c;
    model.initialize_vector(u);
    model.initialize_vector(f);
    model.initialize_vector(c);
    for (const double fraction : {0.9, 1.})
      {
        set_moved_pair<dim>(model, Q, fraction * delta * N, u);
        model.internal_force(u, f);
        model.commit_material_state();
      }
    const double zone    = model.process_zone_opening(u, c);
    const double opening = c * u;
    if (!finite)
      return;
    check_relative(name + "opened by delta along Q N past onset: softening "
                          "area (mm^2)",
                   zone,
                   area,
                   1e-9);
    check_relative(name + "opened by delta along Q N past onset: "
                          "process-zone opening c . u (mm) = delta",
                   opening,
                   delta,
                   1e-9);
  }

  /// Checks 1 and 4 (see the top of the file): the pair of @p text (of the
  /// kinematics) turned; @p tied_points: the tied Gauss points it must
  /// have (0: none).
  template <int dim>
  void
  rotated_pair_checks(
    const std::function<std::string(const std::string &)> &text,
    const std::string                                     &name,
    const unsigned int                                     tied_points)
  {
    const dealii::Tensor<2, dim> Q    = pair_rotation<dim>();
    const double                 area = 4. * 2., delta = 1e-4;
    dealii::Tensor<1, dim>       N, T1;
    N[dim - 1] = 1.;
    T1[0]      = 1.;
    for (const std::string kinematics : {"finite", "small strain"})
      {
        const bool              finite = kinematics == std::string("finite");
        solver::SolidModel<dim> model(model_from_text<dim>(text(kinematics)),
                                      MPI_COMM_WORLD);
        model.setup();
        solver::VectorType u, f;
        model.initialize_vector(u);
        model.initialize_vector(f);
        if (finite && tied_points > 0)
          check(name + "every Gauss point of the lower top tied (" +
                  std::to_string(tied_points) + ")",
                model.n_tied_points() == tied_points);
        if (finite)
          {
            set_moved_pair<dim>(model, Q, dealii::Tensor<1, dim>(), u);
            model.internal_force(u, f);
            check(name + "rigid: every internal force below 1e-8 E11 mm^2",
                  f.linfty_norm() / E11 < 1e-8);
          }
        for (const bool opening : {true, false})
          {
            const dealii::Tensor<1, dim> d0 = opening ? N : T1;
            const double                 K  = opening ? 2e5 : 1.54e5;
            set_moved_pair<dim>(model, Q, delta * d0, u);
            model.internal_force(u, f);
            const dealii::Tensor<1, dim> r     = upper_ply_resultant(model, f);
            const dealii::Tensor<1, dim> d     = Q * d0;
            const double                 along = std::abs(r * d),
                         across                = (r - (r * d) * d).norm();
            const std::string what =
              opening ? "opened along Q N" : "slid along Q T1";
            if (!finite)
              {
                if (root())
                  std::cout << name << what << ", small strain: force at "
                            << std::fixed << std::setprecision(1)
                            << std::atan2(across, along) * 180. / M_PI
                            << " degrees to it" << std::defaultfloat
                            << std::endl;
                continue;
              }
            check_relative(name + what + ": interface force (N) = " +
                             (opening ? "Kn" : "Ks") + " delta A",
                           along,
                           K * delta * area,
                           1e-9);
            check(name + what + ": no force across that direction (1e-9)",
                  across < 1e-9 * K * delta * area);
          }
        check_zone_opening<dim>(model, Q, N, area, finite, name);
      }
  }

  /// Check 1.
  template <int dim>
  void
  rotated_pair()
  {
    rotated_pair_checks<dim>(
      [](const std::string &kinematics) {
        return pair_text(dim, kinematics, "penalty bond", false);
      },
      std::to_string(dim) + "-D bonded [0/0] pair turned by 60 degrees: ",
      0);
  }

  /// The tangent check of checks 2 and 4: the pair of @p model turned,
  /// displaced by @p offset after a committed state at 90 % of it (a
  /// softening point then loads on from softening: the point's mode
  /// mixity is fixed at its onset, which the law's tangent does not
  /// differentiate), and strained by a smooth field of about 1e-3 (the
  /// same on both sides, so the mean deformation is not a rotation): the
  /// relative difference of the tangent action and the central difference.
  template <int dim>
  double
  strained_pair_tangent_error(solver::SolidModel<dim>      &model,
                              const dealii::Tensor<1, dim> &offset)
  {
    solver::VectorType u, f;
    model.initialize_vector(u);
    model.initialize_vector(f);
    set_moved_pair<dim>(model, pair_rotation<dim>(), 0.9 * offset, u);
    model.internal_force(u, f);
    model.commit_material_state();
    set_moved_pair<dim>(model, pair_rotation<dim>(), offset, u);
    solver::VectorType strained(u);
    strained.zero_out_ghost_values();
    for_each_owned_dof(model,
                       [&](const dealii::types::global_dof_index dof,
                           const dealii::Point<dim>             &X,
                           const unsigned int                    c,
                           const auto &) {
                         strained(dof) += 1e-3 *
                                          std::sin(0.7 * X[0] + 0.3 * c) *
                                          (1. + 0.2 * X[dim - 1]);
                       });
    strained.update_ghost_values();
    return tangent_error(model, strained, 3e-8);
  }

  /// Check 2 (see the top of the file): the pair turned, strained by a
  /// smooth field and displaced by @p offset (reference frame).
  template <int dim>
  void
  pair_tangent(const std::string            &law,
               const bool                    cracked,
               const dealii::Tensor<1, dim> &offset,
               const std::string            &what)
  {
    solver::SolidModel<dim> model(model_from_text<dim>(
                                    pair_text(dim, "finite", law, cracked)),
                                  MPI_COMM_WORLD);
    model.setup();
    const double error = strained_pair_tangent_error<dim>(model, offset);
    check(std::to_string(dim) + "-D turned pair, " + what +
            ": the tangent action against the central difference within 1e-6",
          error < 1e-6);
  }

  template <int dim>
  void
  pair_tangents()
  {
    dealii::Tensor<1, dim> open, press;
    open[dim - 1]  = 5e-4;
    open[0]        = 2e-4;
    press[dim - 1] = -2e-4;
    press[0]       = 1e-3;
    pair_tangent<dim>("penalty bond",
                      false,
                      open,
                      "penalty bond opened past onset (softening)");
    pair_tangent<dim>("bilinear",
                      true,
                      press,
                      "failed interface pressed and slipping (contact, "
                      "Coulomb slip)");
  }

  /// Check 3 (see the top of the file).
  void
  coarse_bend()
  {
    double              peak[2] = {0., 0.};
    std::vector<double> orders[2];
    for (const std::string kinematics : {"small strain", "finite"})
      {
        const bool        finite = kinematics == std::string("finite");
        const std::string text =
          "set Kinematics = " + kinematics + "\n" +
          coarse_bend_text("  set Type = static\n  subsection Static\n"
                           "    set Load steps = 45\n"
                           "    set Linear solver = direct\n"
                           "    set Path following = load point\n"
                           "    set Load point displacement = 0.9\n  end\n");
        solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
        model.setup();
        Recorder<2>       recorder(true);
        const std::string stop = run_static_until_stop(model, recorder);
        check("coarse bend, " + kinematics + ": the run reaches 0.9 mm",
              stop.empty());
        if (!stop.empty() && root())
          std::cout << stop << std::endl;
        // Round-off: the direct solver's residuals end at about 2e-9 N
        // here (the smallest of the run); a triple of residuals counts
        // only above 100 times that.
        double floor = 1e30;
        for (const auto &r : recorder.reports)
          for (const double x : r.newton_residuals)
            if (x > 0.)
              floor = std::min(floor, x);
        for (const auto &r : recorder.reports)
          {
            peak[finite]       = std::max(peak[finite], -r.applied_load[1]);
            const double order = newton_order(r.newton_residuals, 100. * floor);
            if (r.dissipated_energy > 0. && order > 0.)
              orders[finite].push_back(order);
          }
        std::sort(orders[finite].begin(), orders[finite].end());
      }
    const auto median = [](const std::vector<double> &x) {
      return x.empty() ? 0. : x[x.size() / 2];
    };
    const auto lowest = [](const std::vector<double> &x) {
      return x.empty() ? 0. : x.front();
    };
    if (root())
      std::cout << "coarse bend: peak " << std::setprecision(4) << peak[1]
                << " N finite, " << peak[0] << " N small strain; Newton "
                << "order of the softening steps (median, lowest): finite "
                << std::setprecision(2) << median(orders[1]) << ", "
                << lowest(orders[1]) << " in " << orders[1].size()
                << " steps; small strain " << median(orders[0]) << ", "
                << lowest(orders[0]) << " in " << orders[0].size() << " steps"
                << std::endl;
    check_relative("coarse bend, finite: peak against small strain (N)",
                   peak[1],
                   peak[0],
                   0.05);
    check("coarse bend, finite: at least 20 softening steps show an order",
          orders[1].size() >= 20);
    check("coarse bend, finite: median Newton order >= 1.8",
          median(orders[1]) >= 1.8);
    check("coarse bend, finite: lowest order within 0.2 of small strain's "
          "(the same pre-asymptotic steps)",
          lowest(orders[1]) >= lowest(orders[0]) - 0.2);
  }
  /// The pair of check 1 as two tied meshes (check 4): a lower block of
  /// @p n_lower cells and an upper one of @p n_upper along x, tied along
  /// y = 1 mm; @p region "all" (with @p law on the tie) or "none".
  std::string
  tied_pair_text(const std::string &kinematics,
                 const std::string &region,
                 const std::string &law,
                 const unsigned int n_lower,
                 const unsigned int n_upper)
  {
    const std::string file = "finite_ties_" + std::to_string(n_lower) + "_" +
                             std::to_string(n_upper) + ".msh";
    write_blocks_mesh(file,
                      {{0., 0., 4., 1., n_lower, 1, 1, 0, 0, 0, 21},
                       {0., 1., 4., 1., n_upper, 1, 2, 0, 0, 22, 0}});
    return "set Dimension = 2\nset Kinematics = " + kinematics +
           "\nset Plane assumption = plane strain\n"
           "subsection Geometry\n  set Type = gmsh\n"
           "  set Stacking sequence = 0/0\n  set Ply thicknesses = 1\n"
           "  set Width = 2\n  subsection Gmsh\n    set Mesh file = " +
           file +
           "\n    set Ply physical groups = 1, 2\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Discrete elements\n  set Region = " +
           region + "\n  subsection Interlaminar\n    set Law = " + law +
           "\n  end\nend\n"
           "subsection Contact\n  set Tied surfaces = 21:22\nend\n";
  }

  /// Check 4, rigid motions of the bonded tie.
  void
  rotated_tied_pair()
  {
    rotated_pair_checks<2>(
      [](const std::string &kinematics) {
        return tied_pair_text(kinematics, "all", "penalty bond", 4, 3);
      },
      "2-D tied [0/0] pair (4 | 3 cells, penalty bond) turned by 60 "
      "degrees: ",
      8);
  }



  /// The largest internal force at a DoF off the outer boundary of the
  /// pair (x = 0, 4 and y = 0, 2 mm) over the largest force, all ranks.
  double
  interior_force_ratio(const solver::SolidModel<2> &model,
                       const solver::VectorType    &f)
  {
    double interior = 0.;
    for_each_owned_dof(model,
                       [&](const dealii::types::global_dof_index dof,
                           const dealii::Point<2>               &X,
                           const unsigned int,
                           const auto &) {
                         const bool outer = std::abs(X[0]) < 1e-9 ||
                                            std::abs(X[0] - 4.) < 1e-9 ||
                                            std::abs(X[1]) < 1e-9 ||
                                            std::abs(X[1] - 2.) < 1e-9;
                         if (!outer)
                           interior = std::max(interior, std::abs(f(dof)));
                       });
    return dealii::Utilities::MPI::max(interior, MPI_COMM_WORLD) /
           f.linfty_norm();
  }

  /// Check 4, the patch test across a tie with nested meshes.
  void
  tied_patch_test()
  {
    dealii::Tensor<2, 2> U = dealii::unit_symmetric_tensor<2>();
    U[0][0] += 0.01;
    U[1][1] -= 0.004;
    U[0][1] = U[1][0]            = 0.003;
    const dealii::Tensor<2, 2> F = pair_rotation<2>() * U;
    for (const std::string region : {"none", "all"})
      {
        solver::SolidModel<2> model(
          model_from_text<2>(tied_pair_text("finite", region, "intact", 4, 2)),
          MPI_COMM_WORLD);
        model.setup();
        solver::VectorType u, f;
        model.initialize_vector(u);
        model.initialize_vector(f);
        u.zero_out_ghost_values();
        for_each_owned_dof(model,
                           [&](const dealii::types::global_dof_index dof,
                               const dealii::Point<2>               &X,
                               const unsigned int                    c,
                               const auto &) { u(dof) = (F * X)[c] - X[c]; });
        u.update_ghost_values();
        model.internal_force(u, f);
        const double      ratio = interior_force_ratio(model, f);
        const std::string name =
          std::string("2-D tied pair (4 | 2 cells, ") +
          (region == std::string("all") ? "all DE, intact faces" : "FE") +
          "), homogeneous F = Q U, finite";
        check(name + ": no force off the outer boundary (1e-10 of the "
                     "largest)",
              ratio < 1e-10);
      }
  }

  /// Check 4, the tangent of the finite tie: the pair turned, strained by
  /// a smooth field and displaced by @p offset, after a committed state at
  /// 90 % of it.
  void
  tied_pair_tangent(const std::string          &region,
                    const std::string          &law,
                    const dealii::Tensor<1, 2> &offset,
                    const std::string          &what)
  {
    solver::SolidModel<2> model(model_from_text<2>(
                                  tied_pair_text("finite", region, law, 4, 3)),
                                MPI_COMM_WORLD);
    model.setup();
    const double error = strained_pair_tangent_error<2>(model, offset);
    check("2-D turned tied pair (4 | 3 cells), " + what +
            ": the tangent action against the central difference within 1e-6",
          error < 1e-6);
  }

  void
  tied_pairs()
  {
    rotated_tied_pair();
    tied_patch_test();
    const dealii::Tensor<1, 2> open({2e-4, 5e-4});
    tied_pair_tangent("none", "intact", open, "FE tie with a jump");
    tied_pair_tangent("all",
                      "penalty bond",
                      open,
                      "penalty bond opened past onset (softening)");
  }
} // namespace



int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rotated_pair<2>();
  rotated_pair<3>();
  pair_tangents<2>();
  pair_tangents<3>();
  tied_pairs();
  coarse_bend();
  return failures();
}
