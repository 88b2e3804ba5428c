#include <plyfrac/io/output_fields.h>

#include <deal.II/base/exceptions.h>

namespace plyfrac
{
  namespace io
  {
    namespace
    {
      template <int dim>
      bool
      with_history(const solver::SolidModel<dim> &model)
      {
        return model.has_material_history();
      }

      template <int dim>
      bool
      with_finite_kinematics(const solver::SolidModel<dim> &model)
      {
        return model.parameters.finite_kinematics();
      }
    } // namespace



    template <int dim>
    const std::vector<PointOutputField<dim>> &
    point_output_fields()
    {
      static const std::vector<PointOutputField<dim>> table = {
        {"displacement",
         "mm",
         dim,
         [](const PointFieldSource<dim> &s) { return &s.displacement; }},
        // Static runs report no velocity (an empty vector).
        {"velocity", "mm/s", dim, [](const PointFieldSource<dim> &s) {
           return s.velocity.size() == s.displacement.size() ? &s.velocity
                                                             : nullptr;
         }}};
      return table;
    }



    template <int dim>
    const std::vector<CellOutputField<dim>> &
    cell_output_fields()
    {
      using Source = CellFieldSource<dim>;
      static const std::vector<CellOutputField<dim>> table = [] {
        std::vector<CellOutputField<dim>> fields;
        // Stress components, global (Voigt xx, yy, zz, xy, yz, zx) and in
        // the ply frame (11, 22, 33, 12, 23, 31), interleaved: stress_xx,
        // stress_11, stress_yy, stress_22, ...
        const char *global_names[6] = {"stress_xx",
                                       "stress_yy",
                                       "stress_zz",
                                       "stress_xy",
                                       "stress_yz",
                                       "stress_zx"};
        const char *ply_names[6]    = {"stress_11",
                                       "stress_22",
                                       "stress_33",
                                       "stress_12",
                                       "stress_23",
                                       "stress_31"};
        for (unsigned int k = 0; k < 6; ++k)
          {
            fields.push_back(
              {global_names[k], "MPa", 1, {}, [k](const Source &s, float *v) {
                 v[0] = s.fields.stress[s.index][k];
               }});
            fields.push_back(
              {ply_names[k], "MPa", 1, {}, [k](const Source &s, float *v) {
                 v[0] = s.fields.ply_stress[s.index][k];
               }});
          }
        const std::vector<CellOutputField<dim>> others = {
          // Fibre direction (global unit vector; 3 components also in 2-D).
          {"fibre",
           "-",
           3,
           {},
           [](const Source &s, float *v) {
             for (unsigned int d = 0; d < 3; ++d)
               v[d] = s.fields.fibre[s.index][d];
           }},
          // Kinematics = finite: the angle of R of F = R U (degrees).
          {"rotation_angle",
           "degrees",
           1,
           with_finite_kinematics<dim>,
           [](const Source &s, float *v) {
             v[0] = s.fields.rotation[s.index];
           }},
          // The ply number (material id).
          {"ply",
           "-",
           1,
           {},
           [](const Source &s, float *v) { v[0] = s.cell->material_id(); }},
          {"mpi_rank",
           "-",
           1,
           {},
           [](const Source &s, float *v) { v[0] = s.cell->subdomain_id(); }},
          {"kappa",
           "-",
           1,
           with_history<dim>,
           [](const Source &s, float *v) { v[0] = s.fields.kappa[s.index]; }},
          {"equivalent_plastic_strain",
           "-",
           1,
           with_history<dim>,
           [](const Source &s, float *v) {
             v[0] = s.fields.plastic_strain[s.index];
           }},
          {"failure_index",
           "-",
           1,
           with_history<dim>,
           [](const Source &s, float *v) {
             v[0] = s.fields.failure_index[s.index];
           }},
          {"fracture_indicator",
           "-",
           1,
           with_history<dim>,
           [](const Source &s, float *v) {
             v[0] = s.fields.fracture_indicator[s.index];
           }},
          // Crack normal (global unit vector; zero where nothing softens).
          {"crack_normal",
           "-",
           3,
           with_history<dim>,
           [](const Source &s, float *v) {
             for (unsigned int d = 0; d < 3; ++d)
               v[d] = s.fields.crack_normal[s.index][d];
           }}};
        fields.insert(fields.end(), others.begin(), others.end());
        return fields;
      }();
      return table;
    }



    template <int dim>
    std::vector<std::string>
    component_names(const CellOutputField<dim> &field)
    {
      if (field.n_components == 1)
        return {field.name};
      Assert(field.n_components <= 3, dealii::ExcNotImplemented());
      const char              *axes[3] = {"_x", "_y", "_z"};
      std::vector<std::string> names;
      for (unsigned int c = 0; c < field.n_components; ++c)
        names.push_back(field.name + axes[c]);
      return names;
    }



    template const std::vector<PointOutputField<2>> &
    point_output_fields<2>();
    template const std::vector<PointOutputField<3>> &
    point_output_fields<3>();
    template const std::vector<CellOutputField<2>> &
    cell_output_fields<2>();
    template const std::vector<CellOutputField<3>> &
    cell_output_fields<3>();
    template std::vector<std::string>
    component_names(const CellOutputField<2> &);
    template std::vector<std::string>
    component_names(const CellOutputField<3> &);
  } // namespace io
} // namespace plyfrac
