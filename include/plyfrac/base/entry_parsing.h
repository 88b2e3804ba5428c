#ifndef plyfrac_base_entry_parsing_h
#define plyfrac_base_entry_parsing_h

#include <plyfrac/base/input_error.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>
#include <deal.II/base/utilities.h>

#include <string>
#include <vector>

namespace plyfrac
{
  /**
   * A comma-separated list of dim numbers (2 or 3 given, the first dim
   * used), e.g. a point (mm) or a velocity (mm/s); throws InputError naming
   * @p section / @p entry.
   */
  template <int dim>
  dealii::Tensor<1, dim>
  parse_components(const std::string &text,
                   const std::string &section,
                   const std::string &entry)
  {
    std::vector<double> values;
    try
      {
        values = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(text));
      }
    catch (...)
      {
        throw InputError(section, entry, "cannot read '" + text + "'");
      }
    if (values.size() < dim || values.size() > 3)
      throw InputError(section,
                       entry,
                       "needs " + std::to_string(dim) +
                         " comma-separated components in a " +
                         std::to_string(dim) + "-D model");
    dealii::Tensor<1, dim> v;
    for (unsigned int d = 0; d < dim; ++d)
      v[d] = values[d];
    return v;
  }



  /**
   * Exactly @p dim comma-separated coordinates (mm) as a point, the others
   * zero; throws InputError naming @p section / @p entry and the faulty
   * part.
   */
  inline dealii::Point<3>
  parse_point(const std::string &text,
              const std::string &section,
              const std::string &entry,
              const unsigned int dim)
  {
    const auto parts = dealii::Utilities::split_string_list(text);
    if (parts.size() != dim)
      throw InputError(section,
                       entry,
                       "'" + text + "' must have " + std::to_string(dim) +
                         " coordinates (mm)");
    dealii::Point<3> p;
    for (unsigned int d = 0; d < dim; ++d)
      try
        {
          p[d] = dealii::Utilities::string_to_double(parts[d]);
        }
      catch (...)
        {
          throw InputError(section,
                           entry,
                           "'" + parts[d] + "' is not a number");
        }
    return p;
  }



  /// A comma-separated list of boundary ids (integers >= 0); throws
  /// InputError naming @p section / @p entry.
  inline std::vector<dealii::types::boundary_id>
  parse_boundary_ids(const std::string &text,
                     const std::string &section,
                     const std::string &entry)
  {
    std::vector<dealii::types::boundary_id> ids;
    for (const std::string &item : dealii::Utilities::split_string_list(text))
      {
        int id = -1;
        try
          {
            id = dealii::Utilities::string_to_int(item);
          }
        catch (...)
          {}
        if (id < 0)
          throw InputError(section,
                           entry,
                           "'" + item + "' is not a boundary id");
        ids.push_back(id);
      }
    return ids;
  }
} // namespace plyfrac

#endif
