#include <plyfrac/base/input_error.h>
#include <plyfrac/base/state_record.h>
#include <plyfrac/base/stop_signal.h>
#include <plyfrac/io/application.h>
#include <plyfrac/io/input_location.h>
#include <plyfrac/io/model_size.h>
#include <plyfrac/io/output_directory.h>
#include <plyfrac/io/output_writer.h>
#include <plyfrac/io/parameter_reader.h>
#include <plyfrac/io/summary_json.h>
#include <plyfrac/solver/load_point_control.h>
#include <plyfrac/solver/run.h>
#include <plyfrac/solver/stable_time_step.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/grid/grid_tools.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace plyfrac
{
  namespace io
  {
    using namespace dealii;

    namespace
    {
      const char *usage =
        "plyfrac: combined finite/discrete element analysis of laminated "
        "composites\n\n"
        "usage:\n"
        "  plyfrac case.prm                run the case (also under mpirun)\n"
        "  plyfrac --steps N case.prm      run only its first N load or time\n"
        "                                  steps (a check of the case)\n"
        "  plyfrac --resume DIR            continue the run whose output\n"
        "                                  folder is DIR from its checkpoint\n"
        "                                  (any number of MPI ranks)\n"
        "  plyfrac --print-parameters      print every parameter with its\n"
        "                                  documentation as a valid .prm\n"
        "  plyfrac --version               version, deal.II version, build\n"
        "  plyfrac --help                  this text\n\n"
        "Units: N, mm, MPa, s, t/mm^3. Results go to Output/Directory:\n"
        "a .pvd for ParaView, statistics.csv, original.prm, parameters.prm.\n";

      /// Distinct mesh vertices (each counted on one rank), all ranks; also
      /// for DG cells, which have no vertex DoFs.
      template <int dim>
      types::global_dof_index
      count_vertices(const solver::SolidModel<dim> &model)
      {
        const std::vector<bool> owned =
          GridTools::get_locally_owned_vertices(model.triangulation);
        const types::global_dof_index n =
          std::count(owned.begin(), owned.end(), true);
        return Utilities::MPI::sum<types::global_dof_index>(n, model.comm);
      }



      /**
       * The energy audit of a state (mJ): kinetic + internal work (stored
       * plus dissipated) + damping work + energy taken by contact = work of
       * the loads and supports + initial kinetic energy, and the error
       * relative to the energy put in.
       */
      template <int dim>
      void
      print_energy_balance(const solver::StepReport<dim> &last,
                           ConditionalOStream            &out)
      {
        const double put_in = last.external_work + last.initial_energy;
        out << "Energy balance (mJ): kinetic " << last.kinetic_energy
            << " + internal work " << last.internal_energy;
        if (last.damping_work != 0.)
          out << " + damping " << last.damping_work;
        if (last.has_contact)
          out << " + contact " << last.contact_energy;
        out << " = external work " << last.external_work;
        if (last.initial_energy != 0.)
          out << " + initial kinetic " << last.initial_energy;
        out << "; error " << last.energy_error();
        if (std::abs(put_in) > 0.)
          out << " (" << 100. * last.energy_error() / std::abs(put_in)
              << " % of the energy put in)";
        out << "\n";
      }



      /// The areas per interface and per ply of the summary (collective).
      template <int dim>
      void
      print_areas(const solver::SolidModel<dim> &model,
                  const solver::StepReport<dim> &last,
                  ConditionalOStream            &out)
      {
        if (last.delaminated_area > 0. || last.damaged_area > 0.)
          {
            out << "Delaminated area (failed): " << last.delaminated_area
                << " mm^2; damaged (softening): " << last.damaged_area
                << " mm^2\n";
            for (const auto &area : model.interface_areas_by_ply_pair())
              if (area.delaminated > 0. || area.damaged > 0.)
                out << "  interface ply " << area.lower_ply << " / ply "
                    << area.upper_ply << ": delaminated " << area.delaminated
                    << " mm^2, damaged " << area.damaged << " mm^2\n";
          }
        for (unsigned int k = 0; k < last.cracked_area.size(); ++k)
          if (last.cracked_area[k] > 0.)
            out << "Cracked area in ply " << k << ": " << last.cracked_area[k]
                << " mm^2\n";
      }



      /// The run's summary on the terminal (collective; rank 0 writes).
      template <int dim>
      void
      print_summary(const solver::SolidModel<dim> &model,
                    const solver::StepReport<dim> &last,
                    ConditionalOStream            &out)
      {
        out << "Final time " << last.time << " s";
        if (last.probes.size() > 0)
          {
            out << "; probe displacements (mm):";
            for (const auto &p : last.probes)
              out << " (" << p << ")";
          }
        out << "\n";
        if (!last.probe_fields.empty())
          {
            out << "Probe fields:";
            for (const auto &field : last.probe_fields)
              out << " " << field.first << " = " << field.second;
            out << "\n";
          }
        for (const auto &r : last.reactions)
          out << "Reaction on boundary " << int(r.first) << " (N): " << r.second
              << "\n";
        for (unsigned int p = 0; p < last.pinned_reactions.size(); ++p)
          out << "Reaction at pinned point " << p << " ("
              << model.pinned_points()[p]
              << ") (N): " << last.pinned_reactions[p] << "\n";
        print_areas(model, last, out);
        if (last.opened_crack_area > 0.)
          out << "Opened crack faces: " << last.opened_crack_area << " mm^2\n";
        if (last.eroded_cells > 0)
          out << "Eroded cells (inverted): " << last.eroded_cells
              << "; the elastic energy they held: " << last.eroded_energy
              << " mJ, part of the internal work\n";
        if (last.has_contact)
          {
            out << "Contact: ";
            if (last.contact_searches > 0)
              out << last.contact_searches << " searches, "
                  << last.late_contact_pairs
                  << " pairs found already in contact (late), ";
            out << last.contact_energy << " mJ taken by contact ("
                << last.friction_dissipation << " mJ by friction)\n";
          }
        if (last.dissipated_energy > 0.)
          out << "Energy dissipated by the ply material and the interfaces: "
              << last.dissipated_energy << " mJ of " << last.internal_energy
              << " mJ internal work\n";
        print_energy_balance(last, out);
      }



      /// Per ply: opened crack faces and the share along the fibres.
      template <int dim>
      void
      print_crack_alignment(const solver::SolidModel<dim> &model,
                            ConditionalOStream            &out)
      {
        const auto alignment = model.crack_alignment_by_ply(15.);
        for (unsigned int k = 0; k < alignment.size(); ++k)
          if (alignment[k].first > 0.)
            out << "Opened crack faces in ply " << k << " ("
                << model.parameters.geometry.laminate.plies[k].angle
                << " deg): " << alignment[k].first << " mm^2, "
                << 100. * alignment[k].second / alignment[k].first
                << " % with normals within 15 deg of the ply's transverse "
                   "direction (cracks along the fibres)"
                << std::endl;
      }



      /// Run the model's solver and print its figures and the summary.
      /**
       * summary.json in the output folder (rank 0; collective for the
       * phase times): @p status ("completed", "stopped at the step limit",
       * "failed") and @p failure, the model, the last state reached (time,
       * energy balance, areas, reactions, probes), the peak load, the
       * solver's figures (@p summary, null for a failed run), @p warnings
       * and the wall times.
       */
      template <int dim>
      void
      write_summary_json(const RunParameters                &run,
                         const solver::ModelParameters<dim> &parameters,
                         const solver::SolidModel<dim>      &model,
                         const OutputWriter<dim>            &writer,
                         const solver::RunSummary           *summary,
                         const std::string                  &status,
                         const std::string                  &failure,
                         const std::vector<std::string>     &warnings,
                         const double                        wall_time,
                         MPI_Comm                            comm)
      {
        const auto   phases  = model.profiler.max_wall_times(comm);
        const double n_cells = model.triangulation.n_global_active_cells();
        const double n_dofs  = model.space->dof_handler.n_dofs();
        const auto   interface_areas = model.interface_areas_by_ply_pair();
        if (Utilities::MPI::this_mpi_process(comm) != 0)
          return;
        const bool is_explicit =
          parameters.solver.type == solver::SolverType::explicit_dynamics;
        JsonObject json;
        json.add("status", status);
        if (!failure.empty())
          json.add("failure", failure);
        json.add("input", run.input_file);
        json.add("model",
                 JsonObject()
                   .add("dimension", double(dim))
                   .add("cells", n_cells)
                   .add("dofs", n_dofs)
                   .add("degree", double(parameters.degree))
                   .add("ranks",
                        double(Utilities::MPI::n_mpi_processes(comm))));
        json.add("solver", is_explicit ? "explicit" : "static");
        const auto vector_of = [](const Tensor<1, dim> &t) {
          std::vector<double> v;
          for (unsigned int d = 0; d < dim; ++d)
            v.push_back(t[d]);
          return v;
        };
        if (writer.has_report())
          {
            const auto &r = writer.last_report();
            JsonObject  state;
            state.add("time_s", r.time)
              .add("step", double(r.step))
              .add("increment", double(r.increment));
            if (r.has_load_point)
              state.add("load_point_displacement_mm",
                        r.load_point_displacement);
            json.add("state", state);
            const double put_in = r.external_work + r.initial_energy;
            json.add("energy_mJ",
                     JsonObject()
                       .add("kinetic", r.kinetic_energy)
                       .add("internal_work", r.internal_energy)
                       .add("external_work", r.external_work)
                       .add("damping", r.damping_work)
                       .add("contact", r.contact_energy)
                       .add("initial_kinetic", r.initial_energy)
                       .add("dissipated", r.dissipated_energy)
                       .add("friction", r.friction_dissipation)
                       .add("balance_error", r.energy_error())
                       .add("balance_error_percent",
                            put_in != 0.
                              ? 100. * r.energy_error() / std::abs(put_in)
                              : 0.));
            const auto &peak = writer.peak();
            JsonObject  peak_json;
            peak_json.add("load_N", peak.load)
              .add("what", peak.what)
              .add("time_s", peak.time)
              .add("step", double(peak.step))
              .add("increment", double(peak.increment));
            if (peak.has_load_point)
              peak_json.add("load_point_displacement_mm",
                            peak.load_point_displacement);
            json.add("peak", peak_json);
            JsonObject per_interface;
            for (const auto &area : interface_areas)
              per_interface.add("ply " + std::to_string(area.lower_ply) +
                                  " / ply " + std::to_string(area.upper_ply),
                                JsonObject()
                                  .add("delaminated", area.delaminated)
                                  .add("damaged", area.damaged));
            json.add("areas_mm2",
                     JsonObject()
                       .add("delaminated", r.delaminated_area)
                       .add("damaged", r.damaged_area)
                       .add("opened_crack", r.opened_crack_area)
                       .add("cracked_per_ply", r.cracked_area)
                       .add("per_interface", per_interface));
            JsonObject reactions;
            for (const auto &reaction : r.reactions)
              reactions.add("boundary " + std::to_string(reaction.first),
                            vector_of(reaction.second));
            for (unsigned int p = 0; p < r.pinned_reactions.size(); ++p)
              reactions.add("pinned point " + std::to_string(p),
                            vector_of(r.pinned_reactions[p]));
            json.add("reactions_N", reactions);
            JsonObject probes;
            for (unsigned int i = 0; i < r.probes.size(); ++i)
              probes.add("probe" + std::to_string(i), vector_of(r.probes[i]));
            json.add("probe_displacements_mm", probes);
            JsonObject probe_fields;
            for (const auto &field : r.probe_fields)
              probe_fields.add(field.first, field.second);
            json.add("probe_fields", probe_fields);
          }
        if (summary && is_explicit)
          {
            const auto &s = summary->explicit_run;
            json.add("explicit",
                     JsonObject()
                       .add("steps", double(s.steps))
                       .add("time_step_s", s.time_step)
                       .add("first_time_step_s", s.first_time_step)
                       .add("time_step_changes", double(s.time_step_changes))
                       .add("estimated_stable_step_s",
                            s.estimated_critical_time_step));
          }
        else if (summary)
          {
            const auto &s = summary->static_run;
            json.add("static",
                     JsonObject()
                       .add("load_steps", double(s.steps))
                       .add("increments", double(s.increments))
                       .add("cutbacks", double(s.cutbacks))
                       .add("newton_iterations", double(s.newton_iterations))
                       .add("linear_iterations", double(s.linear_iterations))
                       .add("linear_solver", s.linear_solver));
          }
        json.add("warnings", warnings);
        json.add("wall_time_s", wall_time);
        JsonObject per_phase;
        for (const auto &phase : phases)
          per_phase.add(phase.first, phase.second);
        json.add("wall_time_per_phase_s", per_phase);
        std::ofstream(run.output.directory + "/summary.json")
          << json.text() << "\n";
      }



      template <int dim>
      solver::RunSummary
      run_solver(const RunParameters                &run,
                 const solver::ModelParameters<dim> &parameters,
                 solver::SolidModel<dim>            &model,
                 OutputWriter<dim>                  &writer,
                 solver::RestartData                *restart,
                 MPI_Comm                            comm,
                 std::ostream                       &terminal)
      {
        const bool         root = Utilities::MPI::this_mpi_process(comm) == 0;
        ConditionalOStream out(terminal, root);
        const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
        const auto n_cells = model.triangulation.n_global_active_cells();
        const auto n_dofs  = model.space->dof_handler.n_dofs();
        const solver::RunSummary summary = solver::run(model, writer, restart);
        if (summary.type == solver::SolverType::explicit_dynamics)
          {
            const auto &s = summary.explicit_run;
            out << "Explicit: " << s.steps << " steps of " << s.time_step
                << " s (estimated stable step "
                << s.estimated_critical_time_step << " s)";
            if (s.time_step_changes > 0)
              out << "; the smallest step, the first was " << s.first_time_step
                  << " s and the step changed " << s.time_step_changes
                  << " time(s)";
            out << std::endl;
            if (s.load_point_control)
              out << "Quasi-static: peak load " << s.peak_load
                  << " N at a load point displacement of "
                  << s.peak_load_point_displacement
                  << " mm; kinetic energy there "
                  << 100. * s.kinetic_ratio_at_peak
                  << " % of the internal energy"
                  << (s.collapsed ? "; ended at the collapse" : "")
                  << std::endl;
            print_summary(model, writer.last_report(), out);
            print_crack_alignment(model, out);
            if (run.output.print_timing)
              {
                const double core_seconds = s.wall_seconds_stepping * n_ranks;
                const double n_q =
                  std::pow(parameters.degree + 1, dim) * double(n_cells);
                const double vertices = count_vertices(model);
                out << std::setprecision(4) << "Throughput per core: "
                    << n_cells * double(s.steps) / core_seconds
                    << " cell-steps/s, "
                    << n_dofs * double(s.steps) / core_seconds
                    << " DoF-steps/s, " << n_q * s.steps / core_seconds
                    << " quadrature-point-steps/s, "
                    << vertices * s.steps / core_seconds << " vertex-steps/s ("
                    << s.wall_seconds_stepping << " s stepping, " << vertices
                    << " vertices)" << std::endl;
                out << "Kernel data: "
                    << Utilities::MPI::sum(
                         model.bulk_plies().kernel_bytes_per_cell(), comm) /
                         n_ranks
                    << " bytes per cell, "
                    << Utilities::MPI::sum(model.kernel_bytes_per_face(),
                                           comm) /
                         n_ranks
                    << " bytes per DE face" << std::endl;
              }
          }
        else
          {
            const auto &s = summary.static_run;
            out << "Static: " << s.steps << " load step(s) in " << s.increments
                << " increment(s), " << s.cutbacks << " cut-back(s), "
                << s.newton_iterations << " Newton iteration(s), "
                << s.linear_iterations << " " << s.linear_solver
                << " iteration(s)" << std::endl;
            if (parameters.solver.stabilisation > 0.)
              out << "Stabilisation: the springs carried at most "
                  << s.max_stabilisation_ratio << " of the load (force norms)"
                  << std::endl;
            print_summary(model, writer.last_report(), out);
            if (run.output.print_timing && s.linear_iterations > 0)
              out << std::setprecision(4) << "Linear solver: "
                  << 1e6 * s.wall_seconds_linear * n_ranks /
                       (double(n_dofs) * s.linear_iterations)
                  << " us per DoF per " << s.linear_solver
                  << " iteration (AMG setup included), "
                  << "assembly " << s.wall_seconds_assembly << " s"
                  << std::endl;
            if (run.output.print_timing && s.tangent_assemblies > 0)
              out << std::setprecision(4)
                  << "Tangent assembly: " << s.tangent_assemblies
                  << " assemblies, " << 1e-3 * s.us_per_assembly
                  << " ms each; bulk " << s.us_per_cell
                  << " us per cell, DE faces " << s.us_per_face
                  << " us per face (rank 0)" << std::endl;
            if (run.output.print_timing && s.numeric_factorisations > 0)
              out << std::setprecision(4)
                  << "Direct solver: " << s.symbolic_factorisations
                  << " symbolic factorisation(s) " << s.wall_seconds_symbolic
                  << " s, " << s.numeric_factorisations << " numeric "
                  << s.wall_seconds_numeric << " s ("
                  << 1e6 * s.wall_seconds_numeric * n_ranks /
                       (double(n_dofs) * s.numeric_factorisations)
                  << " us per DoF each), " << s.reused_factorisations
                  << " tangent(s) unchanged (the factorisation reused), "
                  << "solves " << s.wall_seconds_direct_solves << " s"
                  << std::endl;
            if (run.output.print_timing && s.preconditioned_solves > 0)
              out << "Factorisation reuse: " << s.preconditioned_solves
                  << " solve(s) by GMRES on a kept factorisation, "
                  << s.preconditioned_iterations << " iteration(s) ("
                  << std::setprecision(3)
                  << double(s.preconditioned_iterations) /
                       s.preconditioned_solves
                  << " per solve)" << std::endl;
          }
        return summary;
      }



      /**
       * The interior penalty factor from which on the explicit DE faces
       * next to softening cells (discretization::Formulation::
       * secant_face_symmetry) came close to the model without DE faces in
       * the seed cases: 4 times the default 2 p (p + 1) for degree @p p
       * (doc/cases/de_face_check.sh).
       */
      double
      explicit_face_penalty(const unsigned int p)
      {
        return 4. * 2. * p * (p + 1.);
      }



      /// True if a ply of the DE region has an inelastic material.
      template <int dim>
      bool
      inelastic_ply_in_de_region(const solver::ModelParameters<dim> &parameters)
      {
        const auto &discrete = parameters.discrete;
        const auto &plies    = parameters.geometry.laminate.plies;
        for (unsigned int k = 0; k < plies.size(); ++k)
          if (discrete.region != discretization::RegionType::plies ||
              std::find(discrete.plies.begin(), discrete.plies.end(), k) !=
                discrete.plies.end())
            if (parameters.materials[plies[k].material]
                  .create_model()
                  ->inelastic())
              return true;
        return false;
      }



      /**
       * True for an explicit run with inelastic plies in its DE region below
       * explicit_face_penalty(): its DE faces next to softening cells are
       * then far from the model without DE faces (doc/cases/bend_120.md,
       * "Smeared crack"; doc/cases/plate_impact.md).
       */
      template <int dim>
      bool
      explicit_de_faces_suspect(const solver::ModelParameters<dim> &parameters)
      {
        return parameters.solver.type ==
                 solver::SolverType::explicit_dynamics &&
               parameters.has_discrete_region() &&
               inelastic_ply_in_de_region(parameters) &&
               parameters.discrete.penalty_factor(parameters.degree) <
                 explicit_face_penalty(parameters.degree) * (1. - 1e-12);
      }



      /// A shell word of @p text (single quotes, quotes inside escaped).
      std::string
      shell_quoted(const std::string &text)
      {
        std::string quoted = "'";
        for (const char c : text)
          quoted += (c == '\'' ? std::string("'\\''") : std::string(1, c));
        return quoted + "'";
      }



      /**
       * Output/Plots: run plyfrac-plot (beside this executable) on the
       * output folder; a failure is a warning.
       */
      void
      write_plots(const std::string &directory, std::ostream &terminal)
      {
        std::error_code             error;
        const std::filesystem::path self =
          std::filesystem::read_symlink("/proc/self/exe", error);
        const std::filesystem::path script =
          self.parent_path() / "plyfrac-plot";
        if (error || !std::filesystem::exists(script))
          {
            terminal << "Warning: Output/Plots: no plyfrac-plot beside "
                     << self.string() << "; no plots written" << std::endl;
            return;
          }
        terminal << std::flush;
        const int code = std::system(
          (shell_quoted(script.string()) + " " + shell_quoted(directory))
            .c_str());
        if (code != 0)
          terminal << "Warning: Output/Plots: plyfrac-plot failed (status "
                   << code << "); the run's results are complete" << std::endl;
      }



      /**
       * The checkpoint of the output folder @p directory: checkpoint, or
       * checkpoint.old if a run was stopped while it put a new one in place
       * (FOLDER/state.txt complete). Returns why there is none ("" if
       * found).
       */
      std::string
      find_checkpoint(const std::string &directory, std::string &folder)
      {
        namespace fs = std::filesystem;
        if (!fs::is_directory(directory))
          return "no such folder";
        for (const char *name : {"checkpoint", "checkpoint.old"})
          {
            const std::string candidate = directory + "/" + name;
            std::ifstream     in(candidate + "/state.txt");
            StateRecord       state;
            state.read(in, candidate + "/state.txt");
            if (state.has("complete"))
              {
                folder = candidate;
                return "";
              }
          }
        return "it holds no complete checkpoint (write one with "
               "Output/Checkpoint interval or Checkpoint minutes, or stop an "
               "explicit run with SIGTERM or Ctrl-C)";
      }



      template <int dim>
      int
      run_model(const RunParameters                &run,
                const solver::ModelParameters<dim> &parameters,
                MPI_Comm                            comm,
                std::ostream                       &terminal)
      {
        const bool         root = Utilities::MPI::this_mpi_process(comm) == 0;
        ConditionalOStream out(terminal, root);
        Timer              total;
        total.start();

        // A model that cannot fit is refused before its mesh is built; a
        // large one says what it builds.
        const ModelSizeEstimate size = estimate_model_size(parameters);
        check_model_fits(size, comm);
        if (size.known && size.cells > 2e6)
          out << "Building a mesh of about " << std::setprecision(3)
              << size.cells << " cells (" << size.dofs << " DoFs, at least "
              << size.bytes / 1e9 << " GB) ..." << std::endl;

        const bool explicit_run =
          parameters.solver.type == solver::SolverType::explicit_dynamics;
        solver::SolidModel<dim> model(parameters, comm);
        solver::RestartData     restart;
        const bool              resuming = !run.output.resume_from.empty();
        if (resuming)
          {
            const std::string folder = run.output.resume_from;
            std::ifstream     in(folder + "/state.txt");
            restart.state.read(in, folder + "/state.txt");
            restart.vectors.resize(explicit_run
                                     ? solver::n_explicit_checkpoint_vectors
                                     : solver::n_static_checkpoint_vectors);
            model.setup_from_checkpoint(folder + "/model", restart.vectors);
          }
        else
          model.setup();
        // A stop signal writes a checkpoint (issue 22).
        install_stop_signal_handlers();
        const ProbeFields<dim> probe_selection =
          select_probe_fields(run.output.probe_fields, model);
        // Explicit load-point control needs loads that change with t:
        // checked here, before anything is written.
        if (parameters.solver.type == solver::SolverType::explicit_dynamics)
          solver::LoadPointControl<dim>(model, parameters.solver)
            .setup(model.lumped_mass(), 1.);

        // A fixed explicit time step above the model's stable one (without
        // contact, which only lowers it): refused before anything is
        // written (the explicit solver checks again with contact).
        if (!resuming &&
            parameters.solver.type == solver::SolverType::explicit_dynamics &&
            parameters.solver.time_step > 0. &&
            !parameters.solver.allow_unstable_time_step)
          {
            const double stable = solver::estimate_critical_time_step(
              model, parameters.solver.power_iterations);
            if (parameters.solver.time_step > stable)
              {
                std::ostringstream s;
                s << std::setprecision(3) << "the time step "
                  << parameters.solver.time_step
                  << " s exceeds the stable step estimated for this model, "
                  << stable
                  << " s (power iteration on M^-1 K): lower it, set it to 0 "
                     "(Safety factor times the estimate), or set "
                     "Solver/Explicit/Allow unstable time step = true";
                throw InputError("Solver/Explicit", "Time step", s.str());
              }
          }

        // Only now, with valid input and a valid model, touch the disk; a
        // directory that cannot be made stops every rank with one message.
        // The directory is locked for this run and cleared of an earlier
        // run's files (OutputDirectory).
        std::string     disk_error;
        OutputDirectory directory;
        if (root)
          {
            disk_error = directory.acquire(run.output.directory,
                                           run.output.base_name,
                                           !resuming);
            if (disk_error.empty() && !resuming)
              {
                std::ofstream(run.output.directory + "/original.prm")
                  << run.input_text;
                std::ofstream(run.output.directory + "/parameters.prm")
                  << run.full_parameters;
              }
          }
        disk_error = Utilities::MPI::broadcast(comm, disk_error, 0);
        if (!disk_error.empty())
          throw InputError("Output", "Directory", disk_error);

        const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
        const auto n_cells = model.triangulation.n_global_active_cells();
        const auto n_dofs  = model.space->dof_handler.n_dofs();
        out << "plyfrac " << dim << "-D: " << n_cells << " cells, " << n_dofs
            << " DoFs, degree " << parameters.degree << ", " << n_ranks
            << " MPI rank(s)" << std::endl;
        std::vector<std::string> warnings = model.setup_warnings();
        if (explicit_de_faces_suspect(parameters))
          {
            std::ostringstream w;
            w << "Warning: an explicit run with inelastic plies in the DE "
                 "region at Discrete elements/Penalty factor = "
              << parameters.discrete.penalty_factor(parameters.degree)
              << ": the DE faces next to softening cells are not consistent, "
                 "and at this penalty the seed cases dissipate far more or "
                 "far less than the same model without DE faces "
                 "(doc/cases/de_face_check.sh); 4 times the default ("
              << explicit_face_penalty(parameters.degree)
              << ") brought them close to it, at half the time step";
            warnings.push_back(w.str());
          }
        for (const std::string &warning : warnings)
          out << warning << std::endl;

        OutputWriter<dim> writer(run.output, comm, terminal);
        writer.set_probe_fields(probe_selection);
        writer.set_input(run.input_file, run.input_text);
        if (resuming)
          writer.resume(restart.state);
        solver::RunSummary summary;
        std::string        status = "completed";
        try
          {
            summary = run_solver(run,
                                 parameters,
                                 model,
                                 writer,
                                 resuming ? &restart : nullptr,
                                 comm,
                                 terminal);
          }
        catch (const solver::RunStopped &)
          {
            status = "stopped by a signal after a checkpoint";
            out << "The state at the checkpoint:" << std::endl;
            print_summary(model, writer.last_report(), out);
          }
        catch (const StepLimitReached &)
          {
            status = "stopped at the step limit";
            out << "Stopped after step " << run.output.step_limit
                << ", as asked (--steps); the state there:" << std::endl;
            print_summary(model, writer.last_report(), out);
          }
        catch (const RunError &e)
          {
            // The reason follows (run_parameters); first the state reached.
            if (writer.has_report())
              {
                out << "The run failed; the last state it reached:\n";
                print_summary(model, writer.last_report(), out);
              }
            write_summary_json(run,
                               parameters,
                               model,
                               writer,
                               nullptr,
                               "failed",
                               e.what(),
                               warnings,
                               total.wall_time(),
                               comm);
            throw;
          }
        write_summary_json(run,
                           parameters,
                           model,
                           writer,
                           status == "completed" ? &summary : nullptr,
                           status,
                           "",
                           warnings,
                           total.wall_time(),
                           comm);
        if (run.output.print_timing)
          {
            model.profiler.print(comm, terminal);
            out << "Wall time " << total.wall_time() << " s" << std::endl;
          }
        if (run.output.write_fields)
          out << "Open " << run.output.directory << "/" << run.output.base_name
              << ".pvd in ParaView." << std::endl;
        if (run.output.plots && root)
          write_plots(run.output.directory, terminal);
        return 0;
      }



      int
      run_parameters(const RunParameters &run,
                     MPI_Comm             comm,
                     std::ostream        &out,
                     std::ostream        &err)
      {
        const bool root = Utilities::MPI::this_mpi_process(comm) == 0;
        try
          {
            return run.dimension == 2 ? run_model(run, run.model_2d, comm, out)
                                      : run_model(run, run.model_3d, comm, out);
          }
        catch (const InputError &e)
          {
            // Errors found while building the model (e.g. tied surfaces
            // without partners): the entry's line, if the file sets it.
            const unsigned int line =
              locate_entry(run.input_text, e.subsection, e.entry);
            if (root)
              err << "plyfrac: error in " << run.input_file
                  << (line > 0 ? ", line " + std::to_string(line) : "")
                  << ", entry '" << e.path() << "': " << e.what() << std::endl;
            return 1;
          }
        catch (const RunError &e)
          {
            if (root)
              err << "plyfrac: the run failed: " << e.what() << std::endl;
            return 2;
          }
      }
    } // namespace



    int
    run_case_text(const std::string &text,
                  const std::string &name,
                  MPI_Comm           comm,
                  std::ostream      &out,
                  std::ostream      &err)
    {
      RunParameters run;
      try
        {
          run = read_parameters_from_text(text, name);
        }
      catch (const InputFileError &e)
        {
          if (Utilities::MPI::this_mpi_process(comm) == 0)
            err << "plyfrac: error: " << e.what() << std::endl;
          return 1;
        }
      return run_parameters(run, comm, out, err);
    }



    int
    run_application(int argc, char **argv, MPI_Comm comm)
    {
      const bool root = Utilities::MPI::this_mpi_process(comm) == 0;
      try
        {
          // plyfrac [--steps N] case.prm
          std::vector<std::string> arguments(argv + 1, argv + argc);
          // plyfrac [--steps N] --resume DIR
          std::string resume_directory;
          if (arguments.size() >= 2 &&
              arguments[arguments.size() - 2] == "--resume")
            {
              resume_directory = arguments.back();
              arguments.pop_back();
              arguments.back() = "(resume)";
            }
          unsigned int step_limit = 0;
          if (arguments.size() == 3 && arguments[0] == "--steps")
            {
              const std::string &n = arguments[1];
              if (n.empty() || n.size() > 9 ||
                  n.find_first_not_of("0123456789") != std::string::npos ||
                  std::stoul(n) == 0)
                {
                  if (root)
                    std::cerr << "plyfrac: error: --steps needs a whole "
                                 "number of steps >= 1, not '"
                              << n << "'" << std::endl;
                  return 1;
                }
              step_limit = std::stoul(n);
              arguments.erase(arguments.begin(), arguments.begin() + 2);
            }
          if (arguments.size() != 1)
            {
              if (root)
                std::cerr << usage;
              return 1;
            }
          const std::string argument = arguments[0];
          if (argument == "--help" || argument == "-h")
            {
              if (root)
                std::cout << usage;
              return 0;
            }
          if (argument == "--print-parameters")
            {
              if (root)
                std::cout << default_parameters();
              return 0;
            }
          if (argument.rfind("--", 0) == 0)
            {
              if (root)
                std::cerr << "plyfrac: error: unknown option '" << argument
                          << "'\n\n"
                          << usage;
              return 1;
            }
          RunParameters run;
          if (!resume_directory.empty())
            {
              std::string       folder;
              const std::string message =
                find_checkpoint(resume_directory, folder);
              if (!message.empty())
                {
                  if (root)
                    std::cerr << "plyfrac: error: --resume " << resume_directory
                              << ": " << message << std::endl;
                  return 1;
                }
              try
                {
                  std::ifstream in(folder + "/state.txt");
                  StateRecord   state;
                  state.read(in, folder + "/state.txt");
                  std::ifstream     input(folder + "/input.prm");
                  std::stringstream text;
                  text << input.rdbuf();
                  const std::string name  = state.get_text("input_file");
                  const std::size_t slash = name.rfind('/');
                  run = read_parameters_from_text(text.str(),
                                                  name,
                                                  slash == std::string::npos
                                                    ? "."
                                                    : name.substr(0, slash));
                }
              catch (const std::exception &e)
                {
                  if (root)
                    std::cerr << "plyfrac: error: --resume " << resume_directory
                              << ": " << e.what() << std::endl;
                  return 1;
                }
              run.output.directory   = resume_directory;
              run.output.resume_from = folder;
              run.output.step_limit  = step_limit;
              if (root)
                std::cout << "Resuming the run of " << run.input_file
                          << " from " << folder << std::endl;
              return run_parameters(run, comm, std::cout, std::cerr);
            }
          try
            {
              run = read_parameters(argument);
            }
          catch (const InputFileError &e)
            {
              if (root)
                std::cerr << "plyfrac: error: " << e.what() << std::endl;
              return 1;
            }
          run.output.step_limit = step_limit;
          return run_parameters(run, comm, std::cout, std::cerr);
        }
      catch (const std::exception &e)
        {
          std::cerr << "plyfrac: internal error: " << e.what() << std::endl;
          return 3;
        }
      catch (...)
        {
          std::cerr << "plyfrac: unknown internal error" << std::endl;
          return 3;
        }
    }
  } // namespace io
} // namespace plyfrac
