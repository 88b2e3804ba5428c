#ifndef plyfrac_io_output_fields_h
#define plyfrac_io_output_fields_h

#include <plyfrac/solver/solid_model.h>

#include <deal.II/grid/tria.h>

#include <functional>
#include <string>
#include <vector>

namespace plyfrac
{
  namespace io
  {
    /// What the getter of a cell field sees: one locally owned cell.
    template <int dim>
    struct CellFieldSource
    {
      const solver::SolidModel<dim>                                   &model;
      const solver::CellFields                                        &fields;
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell;
      /// The cell's active_cell_index(), the index into @p fields.
      unsigned int index;
    };

    /**
     * A cell field of the .vtu files (one value per cell, per component).
     * A field of one component is written as @p name, one of two or
     * three as name_x, name_y[, name_z].
     */
    template <int dim>
    struct CellOutputField
    {
      std::string name;
      /// For documentation and help texts ("-": dimensionless).
      std::string  unit;
      unsigned int n_components;
      /// Whether the model has the field (e.g. material history); empty:
      /// every model.
      std::function<bool(const solver::SolidModel<dim> &)> written;
      /// Fills values[0 .. n_components) for the cell.
      std::function<void(const CellFieldSource<dim> &, float *values)> get;
    };

    /// What the getter of a point field sees.
    template <int dim>
    struct PointFieldSource
    {
      const solver::SolidModel<dim> &model;
      /// Ghosted solution vectors of the report.
      const solver::VectorType &displacement;
      const solver::VectorType &velocity;
    };

    /// A vector field of the .vtu files given by a finite element vector
    /// (its dim components are written as one vector called @p name).
    template <int dim>
    struct PointOutputField
    {
      std::string  name;
      std::string  unit;
      unsigned int n_components;
      /// The vector to write, null when the report has none.
      std::function<const solver::VectorType *(const PointFieldSource<dim> &)>
        get;
    };

    /**
     * The fields of the .vtu files, in the order they are written: first
     * the point fields, then the cell fields. Adding an output field is
     * one entry in one of these tables (source/io/output_fields.cc).
     */
    template <int dim>
    const std::vector<PointOutputField<dim>> &
    point_output_fields();

    template <int dim>
    const std::vector<CellOutputField<dim>> &
    cell_output_fields();

    /// The names of the components of @p field as written (name, or
    /// name_x, name_y[, name_z]).
    template <int dim>
    std::vector<std::string>
    component_names(const CellOutputField<dim> &field);
  } // namespace io
} // namespace plyfrac

#endif
