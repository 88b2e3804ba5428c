#include <plyfrac/base/input_error.h>
#include <plyfrac/base/stop_signal.h>
#include <plyfrac/io/output_fields.h>
#include <plyfrac/io/output_writer.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/numerics/data_out.h>

#include <zlib.h>

#include <csignal>
#include <filesystem>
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
                                    const bool last_step_of_run)
    {
      // The step limit: a last step of its own.
      limit_due = parameters.step_limit > 0 && step >= parameters.step_limit;
      const bool last_step = last_step_of_run || limit_due;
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
      last              = r;
      if (!probe_fields.displacement)
        last.probes.clear();
      if (probe_fields.velocity || !probe_fields.cell_fields.empty())
        last.probe_fields =
          evaluate_probe_fields(probe_fields, model, displacement, velocity);
      ++n_reports;
      track_peak(last);
      if (fields_due)
        write_fields(model, last, displacement, velocity);
      if (statistics_due)
        write_statistics(last);
      if (limit_due)
        throw StepLimitReached();
    }



    template <int dim>
    void
    OutputWriter<dim>::report_increment(const solver::SolidModel<dim> &model,
                                        const solver::StepReport<dim> &r)
    {
      const auto timing = model.profiler.scope(Profiler::Phase::output);
      // The last converged state, also inside a load step (the summary of
      // a run that fails in a snap-back).
      last = r;
      ++n_reports;
      track_peak(r);
      write_statistics(r);
    }



    template <int dim>
    void
    OutputWriter<dim>::track_peak(const solver::StepReport<dim> &r)
    {
      // The label is built only for a new peak.
      const auto consider = [&](const double load, const auto &label) {
        if (load > largest.load)
          {
            largest.load                    = load;
            largest.what                    = label();
            largest.time                    = r.time;
            largest.step                    = r.step;
            largest.increment               = r.increment;
            largest.has_load_point          = r.has_load_point;
            largest.load_point_displacement = r.load_point_displacement;
          }
      };
      consider(r.applied_load.norm(),
               [] { return std::string("applied load"); });
      for (const auto &reaction : r.reactions)
        consider(reaction.second.norm(), [&] {
          return "reaction on boundary " + std::to_string(reaction.first);
        });
      for (unsigned int p = 0; p < r.pinned_reactions.size(); ++p)
        consider(r.pinned_reactions[p].norm(), [p] {
          return "reaction at pinned point " + std::to_string(p);
        });
    }



    namespace
    {
      /**
       * @p values as a VTK binary array of a zlib-compressed file: the
       * base64 of the header (one block: 1, its size, the size of the last
       * block, the compressed size; UInt32) followed by the base64 of the
       * block compressed by zlib.
       */
      std::string
      compressed_base64(const std::vector<float> &values)
      {
        const uLong                size  = values.size() * sizeof(float);
        uLongf                     bytes = compressBound(size);
        std::vector<unsigned char> packed(bytes);
        if (compress2(packed.data(),
                      &bytes,
                      reinterpret_cast<const Bytef *>(values.data()),
                      size,
                      Z_BEST_SPEED) != Z_OK)
          throw RunError("zlib could not compress the cell data");
        packed.resize(bytes);
        const std::uint32_t header[4] = {1,
                                         std::uint32_t(size),
                                         std::uint32_t(size),
                                         std::uint32_t(bytes)};
        const auto *first = reinterpret_cast<const unsigned char *>(header);
        return Utilities::encode_base64(
                 std::vector<unsigned char>(first, first + sizeof(header))) +
               Utilities::encode_base64(packed);
      }



      /**
       * The <CellData> element of this rank's piece: one Float32 array per
       * cell field (its components together), each cell's value repeated
       * for the @p degree^dim output cells DataOut writes it as; compressed
       * like DataOut's arrays when @p compressed (the file declares the
       * zlib compressor), else ascii.
       */
      template <int dim>
      std::string
      cell_data_block(const solver::SolidModel<dim>                   &model,
                      const solver::CellFields                        &fields,
                      const std::vector<const CellOutputField<dim> *> &table,
                      const unsigned int                               degree,
                      const bool compressed)
      {
        const unsigned int sub = Utilities::fixed_power<dim>(degree);
        std::ostringstream block;
        block << std::setprecision(7) << "<CellData>\n";
        std::vector<float> values, array;
        for (const auto *field : table)
          {
            array.clear();
            for (const auto &cell : model.triangulation.active_cell_iterators())
              if (cell->is_locally_owned())
                {
                  values.assign(field->n_components, 0.f);
                  field->get(CellFieldSource<dim>{model,
                                                  fields,
                                                  cell,
                                                  cell->active_cell_index()},
                             values.data());
                  for (unsigned int k = 0; k < sub; ++k)
                    array.insert(array.end(), values.begin(), values.end());
                }
            const bool binary = compressed && !array.empty();
            block << "<DataArray type=\"Float32\" Name=\"" << field->name
                  << "\" NumberOfComponents=\"" << field->n_components
                  << "\" format=\"" << (binary ? "binary" : "ascii") << "\">\n";
            if (binary)
              block << compressed_base64(array) << '\n';
            else
              for (unsigned int k = 0; k < array.size(); ++k)
                block << array[k]
                      << ((k + 1) % field->n_components == 0 ? '\n' : ' ');
            block << "</DataArray>\n";
          }
        block << "</CellData>\n";
        return block.str();
      }



      /// @p text with @p block inserted before the first @p tag.
      std::string
      insert_before(const std::string &text,
                    const std::string &tag,
                    const std::string &block)
      {
        const std::size_t at = text.find(tag);
        if (at == std::string::npos)
          throw std::logic_error("plyfrac: no " + tag +
                                 " in deal.II's VTU output");
        return text.substr(0, at) + block + text.substr(at);
      }



      /**
       * This rank's `<base>_NNNN.<rank>.vtu` (DataOut's point data with
       * the <CellData> element that @p cell_data (compressed) gives added) and,
       * on rank 0, the
       * `.pvtu` record that lists the pieces and declares @p cell_fields;
       * returns the record's name.
       */
      template <int dim, typename CellData>
      std::string
      write_pieces(const DataOut<dim>                              &data_out,
                   const CellData                                  &cell_data,
                   const std::vector<const CellOutputField<dim> *> &cell_fields,
                   const OutputParameters                          &parameters,
                   const unsigned int                               counter,
                   MPI_Comm                                         comm)
      {
        // The names of write_vtu_with_pvtu_record(): <base>_NNNN.<rank>.vtu
        // and <base>_NNNN.pvtu.
        const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
        const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
        const std::string  stem =
          parameters.base_name + "_" + Utilities::int_to_string(counter, 4);
        const auto piece = [&](const unsigned int r) {
          return stem + "." +
                 Utilities::int_to_string(r,
                                          Utilities::needed_digits(n_ranks -
                                                                   1)) +
                 ".vtu";
        };
        const std::string prefix = parameters.directory + "/";
        {
          std::ostringstream vtu;
          data_out.write_vtu(vtu);
          std::ofstream file(prefix + piece(rank));
          // The cell arrays in the file's own binary form if it has one.
          const bool compressed =
            vtu.str().find("compressor=\"vtkZLibDataCompressor\"") !=
            std::string::npos;
          file << insert_before(vtu.str(), "</Piece>", cell_data(compressed));
          if (!file)
            throw RunError("cannot write the field file " + prefix +
                           piece(rank));
        }
        const std::string pvtu = stem + ".pvtu";
        if (rank == 0)
          {
            std::vector<std::string> pieces;
            for (unsigned int r = 0; r < n_ranks; ++r)
              pieces.push_back(piece(r));
            std::ostringstream record;
            data_out.write_pvtu_record(record, pieces);
            std::ostringstream declared;
            declared << "<PCellData>\n";
            for (const auto *field : cell_fields)
              declared << "<PDataArray type=\"Float32\" Name=\"" << field->name
                       << "\" NumberOfComponents=\"" << field->n_components
                       << "\"/>\n";
            declared << "</PCellData>\n";
            std::ofstream(prefix + pvtu)
              << insert_before(record.str(), "<PPoints>", declared.str());
          }
        return pvtu;
      }
    } // namespace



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
      const PointFieldSource<dim> point_source{model, u, v};
      for (const auto &field : point_output_fields<dim>())
        if (const solver::VectorType *vector = field.get(point_source))
          data_out.add_data_vector(
            *vector,
            std::vector<std::string>(field.n_components, field.name),
            DataOut<dim>::type_dof_data,
            std::vector<
              DataComponentInterpretation::DataComponentInterpretation>(
              field.n_components,
              DataComponentInterpretation::component_is_part_of_vector));

      data_out.build_patches(space.mapping[0], space.degree);
      // zlib's fastest level: deal.II's default (best compression) took a
      // third of an explicit run's wall time (prm/plate_impact.prm) for
      // files about 1.3 times smaller.
      DataOutBase::VtkFlags vtk_flags;
      vtk_flags.compression_level = DataOutBase::VtkFlags::best_speed;
      data_out.set_flags(vtk_flags);

      // The cell fields of the table go in as VTK cell data (DataOut
      // writes point data only): each cell is written as degree^dim
      // output cells, in the order of DataOut's patches.
      std::vector<const CellOutputField<dim> *> cell_fields;
      for (const auto &field : cell_output_fields<dim>())
        if (!field.written || field.written(model))
          cell_fields.push_back(&field);
      const auto cell_data = [&](const bool compressed) {
        return cell_data_block(
          model, fields, cell_fields, space.degree, compressed);
      };

      const unsigned int counter = pvd_records.size();
      const std::string  pvtu    = write_pieces(
        data_out, cell_data, cell_fields, parameters, counter, comm);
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
      if (!statistics)
        {
          // The columns, fixed by the first report for the whole run.
          statistics_table       = statistics_columns(r);
          const std::string file = parameters.directory + "/statistics.csv";
          if (resumed_statistics)
            statistics = std::make_unique<std::ofstream>(file, std::ios::app);
          else
            {
              statistics = std::make_unique<std::ofstream>(file);
              write_statistics_header(*statistics, statistics_table);
              *statistics << '\n';
            }
        }
      std::ostream &s = *statistics;
      s << std::setprecision(10);
      write_statistics_row(s, statistics_table, r);
      s << '\n';
      s.flush();
    }



    template <int dim>
    void
    OutputWriter<dim>::after_step(const solver::StepReport<dim> &r)
    {
      if (parameters.progress_interval <= 0.)
        return;
      const double now = wall.wall_time();
      if (first_step_wall < 0.)
        {
          first_step_wall     = now;
          first_step_progress = r.progress;
          last_progress       = now;
          return;
        }
      if (now - last_progress < parameters.progress_interval)
        return;
      last_progress     = now;
      const double done = r.progress - first_step_progress;
      const double left =
        done > 0. ? (now - first_step_wall) * (1. - r.progress) / done : 0.;
      // Explicit runs: the time step; static runs: the load factor and the
      // step's Newton iterations.
      out << "  step " << r.step << "  t = " << r.time << " s  ";
      if (r.time_step > 0.)
        out << "dt = " << r.time_step << " s  ";
      else
        out << "Newton iterations " << r.newton_iterations << "  ";
      out << std::fixed << std::setprecision(1) << 100. * r.progress
          << " %  about " << left << " s left" << std::defaultfloat
          << std::setprecision(6) << std::endl;
    }



    template <int dim>
    void
    OutputWriter<dim>::message(const std::string &text)
    {
      out << text << std::endl;
    }



    namespace
    {
      /// (time, name) records as a list of times and a text of names.
      void
      save_records(StateRecord                                       &state,
                   const std::string                                 &name,
                   const std::vector<std::pair<double, std::string>> &records)
      {
        std::vector<double> times;
        std::string         names;
        for (const auto &record : records)
          {
            times.push_back(record.first);
            names += (names.empty() ? "" : "|") + record.second;
          }
        state.set(name + "_times", times);
        state.set_text(name + "_names", names);
      }

      std::vector<std::pair<double, std::string>>
      read_records(const StateRecord &state, const std::string &name)
      {
        const std::vector<double> times = state.get_vector(name + "_times");
        const std::vector<std::string> names =
          times.empty()
            ? std::vector<std::string>()
            : Utilities::split_string_list(state.get_text(name + "_names"),
                                           '|');
        AssertThrow(names.size() == times.size(),
                    ExcMessage("the checkpoint's " + name + " is damaged"));
        std::vector<std::pair<double, std::string>> records;
        for (unsigned int k = 0; k < times.size(); ++k)
          records.emplace_back(times[k], names[k]);
        return records;
      }

      const char *
      signal_name(const int signal)
      {
        return signal == SIGTERM  ? "SIGTERM"
               : signal == SIGINT ? "SIGINT"
                                  : "a signal";
      }
    } // namespace



    template <int dim>
    bool
    OutputWriter<dim>::checkpoint_due(const unsigned int step, const double)
    {
      const bool interval = parameters.checkpoint_interval > 0 &&
                            step % parameters.checkpoint_interval == 0;
      // Rank 0's clock decides the wall-time checkpoints.
      const bool minutes = Utilities::MPI::this_mpi_process(comm) == 0 &&
                           parameters.checkpoint_minutes > 0. &&
                           wall.wall_time() - last_checkpoint_wall >=
                             60. * parameters.checkpoint_minutes;
      const int signal   = stop_signal_received();
      const int local[2] = {(interval || minutes) ? 1 : 0, signal};
      int       global[2];
      Utilities::MPI::max(local, comm, global);
      if (global[1] != 0 && !stop_requested)
        {
          stop_requested = true;
          out << "Received " << signal_name(global[1])
              << ": writing a checkpoint and stopping" << std::endl;
        }
      return global[0] != 0 || stop_requested;
    }



    template <int dim>
    std::string
    OutputWriter<dim>::begin_checkpoint()
    {
      namespace fs             = std::filesystem;
      const std::string folder = parameters.directory + "/checkpoint.new";
      std::string       error;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::error_code code;
          fs::remove_all(folder, code);
          fs::create_directories(folder, code);
          if (code)
            error = code.message();
        }
      error = Utilities::MPI::broadcast(comm, error, 0);
      if (!error.empty())
        throw RunError("cannot make the checkpoint folder '" + folder +
                       "': " + error);
      return folder + "/model";
    }



    template <int dim>
    bool
    OutputWriter<dim>::finish_checkpoint(StateRecord &state)
    {
      namespace fs = std::filesystem;
      save_records(state, "pvd", pvd_records);
      save_records(state, "interface_pvd", interface_output.records());
      state.set("n_reports", n_reports);
      state.set("peak",
                {largest.load,
                 largest.time,
                 double(largest.step),
                 double(largest.increment),
                 largest.has_load_point ? 1. : 0.,
                 largest.load_point_displacement});
      state.set_text("peak_what", largest.what);
      state.set_text("input_file", input_file);
      const unsigned int step = state.get_unsigned("step");
      const double       t    = state.get("t");
      std::string        error;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          if (statistics)
            statistics->flush();
          state.set("statistics_bytes",
                    statistics ? double(statistics->tellp()) : 0.);
          const std::string dir    = parameters.directory;
          const std::string folder = dir + "/checkpoint.new";
          {
            std::ofstream(folder + "/input.prm") << input_text;
            std::ofstream file(folder + "/state.txt");
            state.write(file);
            file << "complete = 1\n";
            if (!file)
              error = "cannot write " + folder + "/state.txt";
          }
          // The new one in place of the previous, which stays until then.
          std::error_code code;
          if (error.empty())
            {
              if (fs::exists(dir + "/checkpoint"))
                {
                  fs::remove_all(dir + "/checkpoint.old", code);
                  fs::rename(dir + "/checkpoint",
                             dir + "/checkpoint.old",
                             code);
                }
              if (!code)
                fs::rename(folder, dir + "/checkpoint", code);
              if (!code)
                fs::remove_all(dir + "/checkpoint.old", code);
              if (code)
                error = "cannot put the checkpoint in place: " + code.message();
            }
        }
      error = Utilities::MPI::broadcast(comm, error, 0);
      if (!error.empty())
        throw RunError(error);
      last_checkpoint_wall =
        Utilities::MPI::broadcast(comm, wall.wall_time(), 0);
      out << "Checkpoint after step " << step << " (t = " << t << " s) in "
          << parameters.directory << "/checkpoint" << std::endl;
      if (stop_requested)
        out << "Stopped; resume with: plyfrac --resume " << parameters.directory
            << std::endl;
      return stop_requested;
    }



    template <int dim>
    void
    OutputWriter<dim>::resume(const StateRecord &state)
    {
      pvd_records                     = read_records(state, "pvd");
      interface_output.records()      = read_records(state, "interface_pvd");
      n_reports                       = state.get_unsigned("n_reports");
      const std::vector<double> p     = state.get_vector("peak");
      largest.load                    = p.at(0);
      largest.time                    = p.at(1);
      largest.step                    = p.at(2);
      largest.increment               = p.at(3);
      largest.has_load_point          = p.at(4) != 0.;
      largest.load_point_displacement = p.at(5);
      largest.what                    = state.get_text("peak_what");
      resumed_statistics              = true;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          // The rows after the checkpoint (an interrupted run wrote them)
          // go; the resumed run writes them again.
          std::error_code   code;
          const std::string file = parameters.directory + "/statistics.csv";
          if (std::filesystem::exists(file))
            std::filesystem::resize_file(file,
                                         static_cast<std::uintmax_t>(
                                           state.get("statistics_bytes")),
                                         code);
          if (code)
            throw RunError("cannot cut " + file +
                           " to the checkpoint's rows: " + code.message());
        }
    }



    template class OutputWriter<2>;
    template class OutputWriter<3>;
  } // namespace io
} // namespace plyfrac
