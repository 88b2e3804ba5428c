#include <plyfrac/io/summary_json.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace plyfrac
{
  namespace io
  {
    namespace
    {
      std::string
      quoted(const std::string &s)
      {
        std::string out = "\"";
        for (const char c : s)
          switch (c)
            {
              case '"':
                out += "\\\"";
                break;
              case '\\':
                out += "\\\\";
                break;
              case '\n':
                out += "\\n";
                break;
              case '\t':
                out += "\\t";
                break;
              default:
                if (static_cast<unsigned char>(c) < 0x20)
                  {
                    char code[8];
                    std::snprintf(code, sizeof(code), "\\u%04x", c);
                    out += code;
                  }
                else
                  out += c;
            }
        return out + "\"";
      }

      std::string
      number(const double x)
      {
        if (!std::isfinite(x))
          return "null";
        char text[32];
        std::snprintf(text, sizeof(text), "%.17g", x);
        return text;
      }
    } // namespace



    JsonObject &
    JsonObject::add(const std::string &key, const double value)
    {
      members.emplace_back(key, number(value));
      return *this;
    }



    JsonObject &
    JsonObject::add(const std::string &key, const std::string &value)
    {
      members.emplace_back(key, quoted(value));
      return *this;
    }



    JsonObject &
    JsonObject::add(const std::string &key, const char *value)
    {
      return add(key, std::string(value));
    }



    JsonObject &
    JsonObject::add(const std::string &key, const bool value)
    {
      members.emplace_back(key, value ? "true" : "false");
      return *this;
    }



    JsonObject &
    JsonObject::add(const std::string &key, const std::vector<double> &values)
    {
      std::string list = "[";
      for (std::size_t i = 0; i < values.size(); ++i)
        list += (i > 0 ? ", " : "") + number(values[i]);
      members.emplace_back(key, list + "]");
      return *this;
    }



    JsonObject &
    JsonObject::add(const std::string              &key,
                    const std::vector<std::string> &values)
    {
      std::string list = "[";
      for (std::size_t i = 0; i < values.size(); ++i)
        list += (i > 0 ? ", " : "") + quoted(values[i]);
      members.emplace_back(key, list + "]");
      return *this;
    }



    JsonObject &
    JsonObject::add(const std::string &key, const JsonObject &object)
    {
      // Marked for text(): nested objects are indented there.
      members.emplace_back(key, "\x01" + object.text(0));
      return *this;
    }



    std::string
    JsonObject::text(const unsigned int indent) const
    {
      const std::string pad(2 * (indent + 1), ' ');
      std::string       out = "{";
      for (std::size_t i = 0; i < members.size(); ++i)
        {
          std::string value = members[i].second;
          if (!value.empty() && value[0] == '\x01')
            {
              // Re-indent a nested object by this object's depth.
              value = value.substr(1);
              std::string shifted;
              for (const char c : value)
                {
                  shifted += c;
                  if (c == '\n')
                    shifted += std::string(2 * (indent + 1), ' ');
                }
              value = shifted;
            }
          out += (i > 0 ? ",\n" : "\n") + pad + quoted(members[i].first) +
                 ": " + value;
        }
      return out + "\n" + std::string(2 * indent, ' ') + "}";
    }
  } // namespace io
} // namespace plyfrac
