#ifndef plyfrac_io_model_size_h
#define plyfrac_io_model_size_h

#include <plyfrac/solver/model_parameters.h>

#include <mpi.h>

namespace plyfrac
{
  namespace io
  {
    /// What a model will need, known from its parameters alone.
    struct ModelSizeEstimate
    {
      /// Whether the parameters fix the cell count (built-in geometries;
      /// a Gmsh mesh is counted when it is read).
      bool known = false;
      /// Active cells after the global refinements (refined plies count
      /// with their extra refinement).
      double cells = 0.;
      /// Displacement DoFs, counted as on a continuous mesh (a lower bound:
      /// a DE region has more).
      double dofs = 0.;
      /// A lower bound on the memory (bytes) of the whole run: mesh, DoF
      /// numbering, the cell kernel data, the vectors of the solver, the
      /// material history and, for a static run, the tangent matrix.
      double bytes = 0.;
    };

    /// The estimate for @p parameters, before any mesh is built.
    template <int dim>
    ModelSizeEstimate
    estimate_model_size(const solver::ModelParameters<dim> &parameters);

    /**
     * Refuse (InputError of Finite elements/Global refinements, on every
     * rank) a model whose estimate needs more memory than the machine of
     * each rank has available (MemAvailable of /proc/meminfo, shared by the
     * ranks on that machine), before its mesh is built.
     */
    void
    check_model_fits(const ModelSizeEstimate &estimate, MPI_Comm comm);
  } // namespace io
} // namespace plyfrac

#endif
