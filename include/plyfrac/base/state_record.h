#ifndef plyfrac_base_state_record_h
#define plyfrac_base_state_record_h

#include <istream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace plyfrac
{
  /**
   * The scalar state of a run in a checkpoint (issue 22): named numbers,
   * flags and lists written as text, one entry per line. Doubles are
   * written in hexadecimal floating point, so a value read back is the
   * value written, bit for bit. A missing entry on reading is an error
   * naming it (a checkpoint of another version or another solver).
   */
  class StateRecord
  {
  public:
    void
    set(const std::string &name, const double value);

    void
    set(const std::string &name, const std::vector<double> &values);

    void
    set_text(const std::string &name, const std::string &text);

    double
    get(const std::string &name) const;

    unsigned int
    get_unsigned(const std::string &name) const;

    bool
    get_bool(const std::string &name) const
    {
      return get(name) != 0.;
    }

    std::vector<double>
    get_vector(const std::string &name) const;

    std::string
    get_text(const std::string &name) const;

    bool
    has(const std::string &name) const
    {
      return entries.count(name) > 0;
    }

    /// Entries as `name = value` lines; a text value may hold any character
    /// but a newline.
    void
    write(std::ostream &out) const;

    /// Read what write() wrote; @p file names the source in errors.
    void
    read(std::istream &in, const std::string &file);

  private:
    const std::string &
    find(const std::string &name) const;

    std::map<std::string, std::string> entries;
    std::string                        source;
  };
} // namespace plyfrac

#endif
