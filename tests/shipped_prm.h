// The text of a shipped example, prm/<name>: the tests that run the
// examples users start from.
#ifndef plyfrac_tests_shipped_prm_h
#define plyfrac_tests_shipped_prm_h

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace plyfrac_tests
{
  /// The text of the shipped prm/@p name (PLYFRAC_SOURCE_DIR: the
  /// repository, a compile definition of the tests).
  inline std::string
  shipped_prm(const std::string &name)
  {
    std::ifstream file(std::string(PLYFRAC_SOURCE_DIR) + "/prm/" + name);
    if (!file)
      throw std::runtime_error("cannot read prm/" + name);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
  }
} // namespace plyfrac_tests

#endif
