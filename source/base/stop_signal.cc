#include <plyfrac/base/stop_signal.h>

#include <unistd.h>

#include <csignal>

namespace plyfrac
{
  namespace
  {
    volatile std::sig_atomic_t received = 0;

    extern "C" void
    record_signal(int signal)
    {
      if (received == signal)
        _exit(128 + signal);
      received = signal;
    }
  } // namespace



  void
  install_stop_signal_handlers()
  {
    struct sigaction action = {};
    action.sa_handler       = record_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGTERM, &action, nullptr);
    sigaction(SIGINT, &action, nullptr);
  }



  int
  stop_signal_received()
  {
    return received;
  }
} // namespace plyfrac
