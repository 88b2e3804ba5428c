#include <plyfrac/base/state_record.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace plyfrac
{
  namespace
  {
    std::string
    hex(const double x)
    {
      char buffer[64];
      std::snprintf(buffer, sizeof(buffer), "%a", x);
      return buffer;
    }

    double
    from_hex(const std::string &text, const std::string &what)
    {
      char        *end   = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (end == text.c_str())
        throw std::runtime_error(what + ": '" + text + "' is no number");
      return value;
    }
  } // namespace



  void
  StateRecord::set(const std::string &name, const double value)
  {
    entries[name] = hex(value);
  }



  void
  StateRecord::set(const std::string &name, const std::vector<double> &values)
  {
    std::string text = std::to_string(values.size());
    for (const double x : values)
      text += " " + hex(x);
    entries[name] = text;
  }



  void
  StateRecord::set_text(const std::string &name, const std::string &text)
  {
    entries[name] = text;
  }



  const std::string &
  StateRecord::find(const std::string &name) const
  {
    const auto it = entries.find(name);
    if (it == entries.end())
      throw std::runtime_error("the checkpoint " + source + " has no entry '" +
                               name +
                               "' (written by another version of plyfrac or "
                               "by another solver)");
    return it->second;
  }



  double
  StateRecord::get(const std::string &name) const
  {
    return from_hex(find(name), "checkpoint entry '" + name + "'");
  }



  unsigned int
  StateRecord::get_unsigned(const std::string &name) const
  {
    return static_cast<unsigned int>(get(name));
  }



  std::vector<double>
  StateRecord::get_vector(const std::string &name) const
  {
    std::istringstream in(find(name));
    std::size_t        n = 0;
    in >> n;
    std::vector<double> values(n);
    for (double &x : values)
      {
        std::string word;
        in >> word;
        x = from_hex(word, "checkpoint entry '" + name + "'");
      }
    return values;
  }



  std::string
  StateRecord::get_text(const std::string &name) const
  {
    return find(name);
  }



  void
  StateRecord::write(std::ostream &out) const
  {
    for (const auto &entry : entries)
      out << entry.first << " = " << entry.second << '\n';
  }



  void
  StateRecord::read(std::istream &in, const std::string &file)
  {
    source = file;
    entries.clear();
    std::string line;
    while (std::getline(in, line))
      {
        const std::size_t equal = line.find(" = ");
        if (equal == std::string::npos)
          continue;
        entries[line.substr(0, equal)] = line.substr(equal + 3);
      }
  }
} // namespace plyfrac
