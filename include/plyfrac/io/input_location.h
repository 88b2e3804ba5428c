#ifndef plyfrac_io_input_location_h
#define plyfrac_io_input_location_h

#include <string>

namespace plyfrac
{
  namespace io
  {
    /**
     * Line (1-based) of "set @p entry" inside the subsection path
     * @p subsection ("A/B") of the parameter file text @p text, or 0 if
     * the file does not set it (the default applies).
     */
    unsigned int
    locate_entry(const std::string &text,
                 const std::string &subsection,
                 const std::string &entry);
  } // namespace io
} // namespace plyfrac

#endif
