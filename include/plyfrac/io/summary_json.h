#ifndef plyfrac_io_summary_json_h
#define plyfrac_io_summary_json_h

#include <string>
#include <utility>
#include <vector>

namespace plyfrac
{
  namespace io
  {
    /**
     * A JSON object built in order (keys as given, nesting by name), for
     * summary.json: numbers (written with 17 significant digits, so that
     * they read back exactly; NaN and infinities as null), strings
     * (escaped), lists of numbers or strings, and sub-objects.
     */
    class JsonObject
    {
    public:
      JsonObject &
      add(const std::string &key, const double value);
      JsonObject &
      add(const std::string &key, const std::string &value);
      JsonObject &
      add(const std::string &key, const char *value);
      JsonObject &
      add(const std::string &key, const bool value);
      JsonObject &
      add(const std::string &key, const std::vector<double> &values);
      JsonObject &
      add(const std::string &key, const std::vector<std::string> &values);
      JsonObject &
      add(const std::string &key, const JsonObject &object);

      /// The object's text, indented by @p indent levels of two spaces.
      std::string
      text(const unsigned int indent = 0) const;

    private:
      /// Keys and their values' JSON text.
      std::vector<std::pair<std::string, std::string>> members;
    };
  } // namespace io
} // namespace plyfrac

#endif
