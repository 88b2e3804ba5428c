#include <plyfrac/base/input_error.h>
#include <plyfrac/io/probe_fields.h>

#include <deal.II/base/mpi.h>

#include <algorithm>

namespace plyfrac
{
  namespace io
  {
    using namespace dealii;

    namespace
    {
      const char *const stress_group[6]     = {"stress_xx",
                                               "stress_yy",
                                               "stress_zz",
                                               "stress_xy",
                                               "stress_yz",
                                               "stress_zx"};
      const char *const ply_stress_group[6] = {"stress_11",
                                               "stress_22",
                                               "stress_33",
                                               "stress_12",
                                               "stress_23",
                                               "stress_31"};

      /// The unit as a header suffix: "_MPa", "_deg", "" for "-".
      std::string
      unit_suffix(const std::string &unit)
      {
        if (unit == "-" || unit.empty())
          return "";
        if (unit == "degrees")
          return "_deg";
        return "_" + unit;
      }

      /// The cell field called @p name, or null.
      template <int dim>
      const CellOutputField<dim> *
      find_cell_field(const std::string &name)
      {
        for (const auto &field : cell_output_fields<dim>())
          if (field.name == name)
            return &field;
        return nullptr;
      }
    } // namespace



    std::string
    probe_field_help()
    {
      std::string names = "displacement, velocity, stress, ply_stress";
      for (const auto &field : cell_output_fields<3>())
        names += ", " + field.name;
      return names;
    }



    template <int dim>
    ProbeFields<dim>
    select_probe_fields(const std::vector<std::string> &names,
                        const solver::SolidModel<dim>  &model)
    {
      ProbeFields<dim> selection;
      const auto       add = [&](const std::string &name) {
        const CellOutputField<dim> *field = find_cell_field<dim>(name);
        if (field == nullptr)
          throw InputError("Output",
                           "Probe fields",
                           "'" + name +
                             "' is not an output field; the fields are " +
                             probe_field_help());
        if (field->written && !field->written(model))
          throw InputError("Output",
                           "Probe fields",
                           "this model has no field '" + name +
                             "' (it is written only with an inelastic ply "
                                   "material, or, for rotation_angle, with "
                                   "finite kinematics)");
        if (std::find(selection.cell_fields.begin(),
                      selection.cell_fields.end(),
                      field) == selection.cell_fields.end())
          selection.cell_fields.push_back(field);
      };
      for (const std::string &name : names)
        if (name == "displacement")
          selection.displacement = true;
        else if (name == "velocity")
          {
            if (model.parameters.solver.type !=
                solver::SolverType::explicit_dynamics)
              throw InputError("Output",
                               "Probe fields",
                               "'velocity' needs an explicit run (a static "
                               "run has no velocity)");
            selection.velocity = true;
          }
        else if (name == "stress")
          for (const char *component : stress_group)
            add(component);
        else if (name == "ply_stress")
          for (const char *component : ply_stress_group)
            add(component);
        else
          add(name);
      return selection;
    }



    template <int dim>
    std::vector<std::pair<std::string, double>>
    evaluate_probe_fields(const ProbeFields<dim>        &selection,
                          const solver::SolidModel<dim> &model,
                          const solver::VectorType      &displacement,
                          const solver::VectorType      &velocity)
    {
      const char *const                           axes = "xyz";
      std::vector<std::pair<std::string, double>> columns;
      const auto                                  cells = model.probe_cells();
      const unsigned int                          n_probes = cells.size();
      std::vector<Tensor<1, dim>>                 v;
      if (selection.velocity)
        v = model.probe_values(velocity);
      solver::CellFields fields;
      if (!selection.cell_fields.empty())
        fields = model.cell_fields(displacement, cells);
      std::vector<double> local;     // this rank's cell values, summed below
      std::vector<bool>   from_cell; // per column
      std::vector<float>  values;
      for (unsigned int p = 0; p < n_probes; ++p)
        {
          const std::string prefix = "probe" + std::to_string(p) + "_";
          if (selection.velocity)
            for (unsigned int d = 0; d < dim; ++d)
              {
                columns.emplace_back(prefix + "v" + axes[d] + "_mm_per_s",
                                     v[p][d]);
                from_cell.push_back(false);
              }
          const bool here = cells[p].state() == IteratorState::valid;
          for (const auto *field : selection.cell_fields)
            {
              values.assign(field->n_components, 0.f);
              if (here)
                {
                  const typename Triangulation<dim>::active_cell_iterator cell(
                    &model.triangulation, cells[p]->level(), cells[p]->index());
                  field->get(CellFieldSource<dim>{model, fields, cell, p},
                             values.data());
                }
              const auto names = component_names(*field);
              for (unsigned int c = 0; c < field->n_components; ++c)
                {
                  columns.emplace_back(prefix + names[c] +
                                         unit_suffix(field->unit),
                                       0.);
                  from_cell.push_back(true);
                  local.push_back(values[c]);
                }
            }
        }
      // One rank holds each probe: the sum over the ranks is its value.
      Utilities::MPI::sum(local, model.comm, local);
      unsigned int next = 0;
      for (unsigned int c = 0; c < columns.size(); ++c)
        if (from_cell[c])
          columns[c].second = local[next++];
      return columns;
    }



    template ProbeFields<2>
    select_probe_fields(const std::vector<std::string> &,
                        const solver::SolidModel<2> &);
    template ProbeFields<3>
    select_probe_fields(const std::vector<std::string> &,
                        const solver::SolidModel<3> &);
    template std::vector<std::pair<std::string, double>>
    evaluate_probe_fields(const ProbeFields<2> &,
                          const solver::SolidModel<2> &,
                          const solver::VectorType &,
                          const solver::VectorType &);
    template std::vector<std::pair<std::string, double>>
    evaluate_probe_fields(const ProbeFields<3> &,
                          const solver::SolidModel<3> &,
                          const solver::VectorType &,
                          const solver::VectorType &);
  } // namespace io
} // namespace plyfrac
