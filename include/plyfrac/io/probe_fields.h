#ifndef plyfrac_io_probe_fields_h
#define plyfrac_io_probe_fields_h

#include <plyfrac/io/output_fields.h>
#include <plyfrac/solver/solid_model.h>

#include <string>
#include <utility>
#include <vector>

namespace plyfrac
{
  namespace io
  {
    /**
     * The fields that Output/Probe fields asks for at every probe point:
     * any output field by its name in the .vtu files (displacement,
     * velocity, stress_xx, stress_11, fibre, ply, kappa, fracture_indicator,
     * ...), or the groups "stress" (the six global components, MPa) and
     * "ply_stress" (the six in the ply frame, MPa). A cell field is the
     * value of the cell holding the probe, as the .vtu files show it.
     */
    template <int dim>
    struct ProbeFields
    {
      bool                                      displacement = false;
      bool                                      velocity     = false;
      std::vector<const CellOutputField<dim> *> cell_fields;
    };

    /// Every name Output/Probe fields accepts (for the help text).
    std::string
    probe_field_help();

    /**
     * The selection of @p names for @p model. Throws an InputError naming
     * Output/Probe fields for an unknown name, a field the model does not
     * have (e.g. kappa without an inelastic ply) and velocity in a static
     * run.
     */
    template <int dim>
    ProbeFields<dim>
    select_probe_fields(const std::vector<std::string> &names,
                        const solver::SolidModel<dim>  &model);

    /**
     * The statistics.csv columns of the probe fields other than the
     * displacement (which keeps its columns probe<k>_u<axis>_mm), probe by
     * probe: (header, value), e.g. ("probe0_stress_xx_MPa", -12.5),
     * ("probe0_vx_mm_per_s", 3.1), ("probe1_fracture_indicator", 0.2).
     * Collective; @p displacement and @p velocity are ghosted.
     */
    template <int dim>
    std::vector<std::pair<std::string, double>>
    evaluate_probe_fields(const ProbeFields<dim>        &selection,
                          const solver::SolidModel<dim> &model,
                          const solver::VectorType      &displacement,
                          const solver::VectorType      &velocity);
  } // namespace io
} // namespace plyfrac

#endif
