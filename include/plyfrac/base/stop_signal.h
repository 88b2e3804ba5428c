#ifndef plyfrac_base_stop_signal_h
#define plyfrac_base_stop_signal_h

namespace plyfrac
{
  /**
   * SIGTERM and SIGINT (a wall-time limit, Ctrl-C) do not kill a run that
   * can checkpoint: the handler only records the signal, and the solver
   * writes a checkpoint at the end of the step and stops cleanly (issue
   * 22). A second signal of the same kind ends the process at once.
   */
  void
  install_stop_signal_handlers();

  /// The signal received since install_stop_signal_handlers() (0: none).
  int
  stop_signal_received();
} // namespace plyfrac

#endif
