#ifndef plyfrac_discretization_face_topology_h
#define plyfrac_discretization_face_topology_h

namespace plyfrac
{
  namespace discretization
  {
    /**
     * True if face @p f of the active @p cell is evaluated from this side:
     * the finer side of a hanging face, else the side with the lower CellId.
     * False at the boundary and for a refined neighbour. Every interior face
     * has exactly one canonical side, on every partition.
     */
    template <typename Iterator>
    bool
    is_canonical_face(const Iterator &cell, const unsigned int f)
    {
      if (cell->at_boundary(f))
        return false;
      const auto neighbor = cell->neighbor(f);
      if (neighbor->has_children())
        return false;
      return cell->neighbor_is_coarser(f) || cell->id() < neighbor->id();
    }

    /// Number of the face of @p cell's neighbour across its face @p f.
    template <typename Iterator>
    unsigned int
    face_number_on_neighbor(const Iterator &cell, const unsigned int f)
    {
      return cell->neighbor_is_coarser(f)
               ? cell->neighbor_of_coarser_neighbor(f).first
               : cell->neighbor_of_neighbor(f);
    }
  } // namespace discretization
} // namespace plyfrac

#endif
