#ifndef plyfrac_base_stream_capture_h
#define plyfrac_base_stream_capture_h

#include <iostream>
#include <sstream>
#include <string>

namespace plyfrac
{
  /**
   * Captures what is written to a stream (std::cerr by default) while the
   * object lives: for libraries that print their own diagnostics, such as
   * muParser's parse-error dump from deal.II's FunctionParser, so that the
   * user sees one error line of ours instead.
   */
  class StreamCapture
  {
  public:
    explicit StreamCapture(std::ostream &stream = std::cerr)
        : stream(stream)
        , saved(stream.rdbuf(captured.rdbuf()))
    {}

    StreamCapture(const StreamCapture &) = delete;
    StreamCapture &
    operator=(const StreamCapture &) = delete;

    ~StreamCapture()
    {
      stream.rdbuf(saved);
    }

    /// What was written so far.
    std::string
    text() const
    {
      return captured.str();
    }

  private:
    std::ostream      &stream;
    std::ostringstream captured;
    std::streambuf    *saved;
  };
} // namespace plyfrac

#endif
