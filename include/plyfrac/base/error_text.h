#ifndef plyfrac_base_error_text_h
#define plyfrac_base_error_text_h

#include <string>

namespace plyfrac
{
  /**
   * The words of an exception's what() a user needs: of a deal.II exception
   * (file, line, function, condition, "Additional information:", stack
   * trace) only the additional information; whitespace collapsed to single
   * spaces; cut to @p limit characters.
   */
  inline std::string
  plain_error_text(const std::string &what, const std::size_t limit = 2000)
  {
    const std::string key   = "Additional information:";
    const std::size_t start = what.find(key);
    std::string       text =
      (start == std::string::npos ? what : what.substr(start + key.size()));
    const std::size_t stack = text.find("Stacktrace:");
    if (stack != std::string::npos)
      text = text.substr(0, stack);
    std::string out;
    bool        space = false;
    for (const char c : text)
      if (c == '\n' || c == ' ' || c == '\t')
        space = !out.empty();
      else
        {
          if (out.size() >= limit)
            return out + " ... (cut)";
          if (space)
            out += ' ';
          out += c;
          space = false;
        }
    return out;
  }

  /**
   * The reason muParser gives for a parse error in the what() of deal.II's
   * FunctionParser exception (the words after "The parser said:"), or
   * plain_error_text() of it.
   */
  inline std::string
  parser_error_reason(const std::string &what)
  {
    const std::string text = plain_error_text(what, 300);
    const std::string key  = "The parser said: ";
    const std::size_t at   = text.find(key);
    return at == std::string::npos ? text : text.substr(at + key.size());
  }
} // namespace plyfrac

#endif
