#include <plyfrac/io/output_writer.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/numerics/data_out.h>

#include <fstream>
#include <iomanip>
#include <sstream>

namespace plyfrac
{
  namespace io
  {
    using namespace dealii;

    template <int dim>
    OutputWriter<dim>::OutputWriter(const OutputParameters &parameters,
                                    MPI_Comm                comm,
                                    std::ostream           &terminal)
        : parameters(parameters)
        , comm(comm)
        , out(terminal, Utilities::MPI::this_mpi_process(comm) == 0)
        , interface_output(parameters.directory, parameters.base_name, comm)
    {
      wall.start();
    }



    template <int dim>
    bool
    OutputWriter<dim>::wants_report(const unsigned int step,
                                    const double,
                                    const bool last_step)
    {
      fields_due =
        parameters.write_fields && (step == 0 || last_step ||
                                    (parameters.field_interval > 0 &&
                                     step % parameters.field_interval == 0));
      statistics_due =
        (step == 0 || last_step || step % parameters.statistics_interval == 0);
      return fields_due || statistics_due;
    }



    template <int dim>
    void
    OutputWriter<dim>::report(const solver::SolidModel<dim> &model,
                              const solver::StepReport<dim> &r,
                              const solver::VectorType      &displacement,
                              const solver::VectorType      &velocity)
    {
      const auto timing = model.profiler.scope(Profiler::Phase::output);
      last = r;
      if (fields_due)
        write_fields(model, r, displacement, velocity);
      if (statistics_due)
        write_statistics(r);
    }



    template <int dim>
    void
    OutputWriter<dim>::report_increment(const solver::SolidModel<dim> &model,
                                        const solver::StepReport<dim> &r)
    {
      const auto timing = model.profiler.scope(Profiler::Phase::output);
      write_statistics(r);
    }



    template <int dim>
    void
    OutputWriter<dim>::write_fields(const solver::SolidModel<dim> &model,
                                    const solver::StepReport<dim> &r,
                                    const solver::VectorType      &u,
                                    const solver::VectorType      &v)
    {
      const auto              &space = *model.space;
      const solver::CellFields fields =
        r.fields ? *r.fields : model.cell_fields(u);

      DataOut<dim> data_out;
      data_out.attach_dof_handler(space.dof_handler);
      const std::vector<
        DataComponentInterpretation::DataComponentInterpretation>
        vector_type(dim,
                    DataComponentInterpretation::component_is_part_of_vector);
      data_out.add_data_vector(u,
                               std::vector<std::string>(dim, "displacement"),
                               DataOut<dim>::type_dof_data,
                               vector_type);
      if (v.size() == u.size())
        data_out.add_data_vector(v,
                                 std::vector<std::string>(dim, "velocity"),
                                 DataOut<dim>::type_dof_data,
                                 vector_type);

      const unsigned int         n_cells = model.triangulation.n_active_cells();
      const char                *global_names[6] = {"stress_xx",
                                                    "stress_yy",
                                                    "stress_zz",
                                                    "stress_xy",
                                                    "stress_yz",
                                                    "stress_zx"};
      const char                *ply_names[6]    = {"stress_11",
                                                    "stress_22",
                                                    "stress_33",
                                                    "stress_12",
                                                    "stress_23",
                                                    "stress_31"};
      const bool                 history         = model.has_material_history();
      std::vector<Vector<float>> cell_data(6 + 6 + 3 + 2 + (history ? 7 : 0),
                                           Vector<float>(n_cells));
      for (const auto &cell : model.triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const unsigned int i = cell->active_cell_index();
            for (unsigned int k = 0; k < 6; ++k)
              {
                cell_data[k](i)     = fields.stress[i][k];
                cell_data[6 + k](i) = fields.ply_stress[i][k];
              }
            for (unsigned int k = 0; k < 3; ++k)
              cell_data[12 + k](i) = fields.fibre[i][k];
            cell_data[15](i) = cell->material_id();
            cell_data[16](i) = cell->subdomain_id();
            if (history)
              {
                cell_data[17](i) = fields.kappa[i];
                cell_data[18](i) = fields.plastic_strain[i];
                cell_data[19](i) = fields.failure_index[i];
                cell_data[20](i) = fields.fracture_indicator[i];
                for (unsigned int k = 0; k < 3; ++k)
                  cell_data[21 + k](i) = fields.crack_normal[i][k];
              }
          }
      for (unsigned int k = 0; k < 6; ++k)
        {
          data_out.add_data_vector(cell_data[k], global_names[k]);
          data_out.add_data_vector(cell_data[6 + k], ply_names[k]);
        }
      data_out.add_data_vector(cell_data[12], "fibre_x");
      data_out.add_data_vector(cell_data[13], "fibre_y");
      data_out.add_data_vector(cell_data[14], "fibre_z");
      data_out.add_data_vector(cell_data[15], "ply");
      data_out.add_data_vector(cell_data[16], "mpi_rank");
      if (history)
        {
          data_out.add_data_vector(cell_data[17], "kappa");
          data_out.add_data_vector(cell_data[18], "equivalent_plastic_strain");
          data_out.add_data_vector(cell_data[19], "failure_index");
          data_out.add_data_vector(cell_data[20], "fracture_indicator");
          data_out.add_data_vector(cell_data[21], "crack_normal_x");
          data_out.add_data_vector(cell_data[22], "crack_normal_y");
          data_out.add_data_vector(cell_data[23], "crack_normal_z");
        }
      data_out.build_patches(space.mapping[0], space.degree);

      const unsigned int counter = pvd_records.size();
      const std::string  pvtu    = data_out.write_vtu_with_pvtu_record(
        parameters.directory + "/", parameters.base_name, counter, comm, 4);
      pvd_records.emplace_back(r.time, pvtu);
      if (model.has_material_history())
        write_fracture_points(model, counter);
      write_delamination_map(model, counter);

      // The interface faces, once some rank has interface points.
      const auto interface_points = model.interface_points();
      if (Utilities::MPI::sum<unsigned long long>(interface_points.size(),
                                                  comm) > 0)
        interface_output.write(model.triangulation,
                               interface_points,
                               r.time,
                               counter);
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::ofstream pvd(parameters.directory + "/" + parameters.base_name +
                            ".pvd");
          DataOutBase::write_pvd_record(pvd, pvd_records);
        }
    }



    namespace
    {
      /**
       * Gather rows of @p width doubles from all ranks onto rank 0 and
       * write them, with the header x_mm, y_mm[, z_mm], @p columns, to
       * @p file; nothing when no rank has a row.
       */
      void
      write_gathered_csv(const MPI_Comm             comm,
                         const std::vector<double> &rows,
                         const unsigned int         dim,
                         const unsigned int         width,
                         const std::string         &columns,
                         const std::string         &file)
      {
        const std::vector<std::vector<double>> all =
          Utilities::MPI::gather(comm, rows, 0);
        if (Utilities::MPI::this_mpi_process(comm) != 0)
          return;
        std::size_t n = 0;
        for (const auto &part : all)
          n += part.size();
        if (n == 0)
          return;
        std::ofstream csv(file);
        const char   *axes[3] = {"x_mm", "y_mm", "z_mm"};
        for (unsigned int d = 0; d < dim; ++d)
          csv << axes[d] << ",";
        csv << columns << "\n" << std::setprecision(8);
        for (const auto &part : all)
          for (std::size_t i = 0; i + width <= part.size(); i += width)
            for (unsigned int k = 0; k < width; ++k)
              csv << part[i + k] << (k + 1 < width ? "," : "\n");
      }



      /// `<directory>/<base>_<kind>_NNNN.csv`.
      std::string
      numbered_csv(const OutputParameters &parameters,
                   const std::string      &kind,
                   const unsigned int      counter)
      {
        std::ostringstream name;
        name << parameters.directory << "/" << parameters.base_name << "_"
             << kind << "_" << std::setw(4) << std::setfill('0') << counter
             << ".csv";
        return name.str();
      }
    } // namespace



    template <int dim>
    void
    OutputWriter<dim>::write_fracture_points(
      const solver::SolidModel<dim> &model,
      const unsigned int             counter) const
    {
      // Rows of doubles: location, ply, mode, indicator, cracked, area.
      std::vector<double> rows;
      for (const auto &p : model.fracture_points())
        {
          for (unsigned int d = 0; d < dim; ++d)
            rows.push_back(p.location[d]);
          rows.insert(rows.end(),
                      {double(p.ply),
                       double(p.failure_mode),
                       p.fracture_indicator,
                       p.cracked ? 1. : 0.,
                       p.area});
        }
      write_gathered_csv(comm,
                         rows,
                         dim,
                         dim + 5,
                         "ply,failure_mode,fracture_indicator,cracked,area_mm2",
                         numbered_csv(parameters, "fracture", counter));
    }



    template <int dim>
    void
    OutputWriter<dim>::write_delamination_map(
      const solver::SolidModel<dim> &model,
      const unsigned int             counter) const
    {
      // Rows of doubles: location, damage, status, area of the interlaminar
      // points that have passed their onset.
      std::vector<double> rows;
      for (const auto &p : model.interface_points())
        if (!p.crack && p.state.status != interface::InterfaceStatus::bonded)
          {
            for (unsigned int d = 0; d < dim; ++d)
              rows.push_back(p.location[d]);
            rows.insert(rows.end(),
                        {p.state.damage, double(p.state.status), p.area});
          }
      write_gathered_csv(comm,
                         rows,
                         dim,
                         dim + 3,
                         "damage,status,area_mm2",
                         numbered_csv(parameters, "delamination", counter));
    }



    template <int dim>
    void
    OutputWriter<dim>::write_statistics(const solver::StepReport<dim> &r)
    {
      if (Utilities::MPI::this_mpi_process(comm) != 0)
        return;
      const char *axes = "xyz";
      if (!statistics)
        {
          statistics = std::make_unique<std::ofstream>(parameters.directory +
                                                       "/statistics.csv");
          std::ostream &s = *statistics;
          s << "step,time_s,time_step_s,kinetic_energy_mJ,internal_energy_mJ,"
               "external_work_mJ,damping_work_mJ,energy_error_mJ,"
               "dissipated_energy_mJ,plastic_points,delaminated_area_mm2,"
               "opened_crack_area_mm2";
          for (unsigned int d = 0; d < dim; ++d)
            s << ",load_" << axes[d] << "_N";
          for (const auto &reaction : r.reactions)
            for (unsigned int d = 0; d < dim; ++d)
              s << ",reaction_" << int(reaction.first) << "_" << axes[d]
                << "_N";
          for (unsigned int p = 0; p < r.probes.size(); ++p)
            for (unsigned int d = 0; d < dim; ++d)
              s << ",probe" << p << "_u" << axes[d] << "_mm";
          for (unsigned int k = 0; k < r.cracked_area.size(); ++k)
            s << ",cracked_area_ply" << k << "_mm2";
          if (r.has_load_point)
            s << ",load_point_displacement_mm";
          if (r.has_contact)
            {
              s << ",contact_energy_mJ,friction_dissipation_mJ,"
                   "contact_searches,contact_pairs,late_contact_pairs,"
                   "contact_points";
              for (const auto &force : r.contact_forces)
                for (unsigned int d = 0; d < dim; ++d)
                  s << ",contact_" << int(force.first) << "_" << axes[d]
                    << "_N";
              for (unsigned int d = 0; d < dim; ++d)
                s << ",impactor_force_" << axes[d] << "_N";
              for (unsigned int d = 0; d < dim; ++d)
                s << ",impactor_" << axes[d] << "_mm";
            }
          s << ",newton_iterations,linear_iterations\n";
        }
      std::ostream &s = *statistics;
      s << std::setprecision(10) << r.step << ',' << r.time << ','
        << r.time_step << ',' << r.kinetic_energy << ',' << r.internal_energy
        << ',' << r.external_work << ',' << r.damping_work << ','
        << r.energy_error() << ',' << r.dissipated_energy << ','
        << r.plastic_points << ',' << r.delaminated_area << ','
        << r.opened_crack_area;
      for (unsigned int d = 0; d < dim; ++d)
        s << ',' << r.applied_load[d];
      for (const auto &reaction : r.reactions)
        for (unsigned int d = 0; d < dim; ++d)
          s << ',' << reaction.second[d];
      for (const auto &p : r.probes)
        for (unsigned int d = 0; d < dim; ++d)
          s << ',' << p[d];
      for (const double a : r.cracked_area)
        s << ',' << a;
      if (r.has_load_point)
        s << ',' << r.load_point_displacement;
      if (r.has_contact)
        {
          s << ',' << r.contact_energy << ',' << r.friction_dissipation << ','
            << r.contact_searches << ',' << r.contact_pairs << ','
            << r.late_contact_pairs << ',' << r.contact_points;
          for (const auto &force : r.contact_forces)
            for (unsigned int d = 0; d < dim; ++d)
              s << ',' << force.second[d];
          for (unsigned int d = 0; d < dim; ++d)
            s << ',' << r.impactor_force[d];
          for (unsigned int d = 0; d < dim; ++d)
            s << ',' << r.impactor_center[d];
        }
      s << ',' << r.newton_iterations << ',' << r.linear_iterations << '\n';
      s.flush();
    }



    template <int dim>
    void
    OutputWriter<dim>::after_step(const solver::StepReport<dim> &r)
    {
      if (parameters.progress_interval <= 0.)
        return;
      const double now = wall.wall_time();
      if (now - last_progress < parameters.progress_interval)
        return;
      last_progress = now;
      const double left =
        r.progress > 0. ? now * (1. - r.progress) / r.progress : 0.;
      out << "  step " << r.step << "  t = " << r.time
          << " s  dt = " << r.time_step << " s  " << std::fixed
          << std::setprecision(1) << 100. * r.progress << " %  about " << left
          << " s left" << std::defaultfloat << std::setprecision(6)
          << std::endl;
    }



    template <int dim>
    void
    OutputWriter<dim>::message(const std::string &text)
    {
      out << text << std::endl;
    }



    template class OutputWriter<2>;
    template class OutputWriter<3>;
  } // namespace io
} // namespace plyfrac
