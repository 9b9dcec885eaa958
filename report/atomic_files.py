"""Files written whole or not at all, never through a planted link, and an
end by signal that says so.

replace_atomically(path, write, mode) creates a temporary beside path with a
random name (tempfile.mkstemp: O_CREAT | O_EXCL, so no file or link planted
there is followed), calls write(file) on it, and renames it over path; if
writing fails or is interrupted, the temporary is removed and path is left
as it was.  Nothing is renamed once the process that started this one has
ended (stepwise report killed with SIGKILL): guard_parent() remembers it and
asks the kernel for SIGTERM when it dies (PR_SET_PDEATHSIG).
end_by_signals() makes SIGTERM unwind like Ctrl-C (SIGINT), so those
removals run, and the process still ends by the signal (exit status
128 + signal in the shell)."""

import ctypes
import os
import signal
import sys
import tempfile

_parent = None  # the pid of the process that started this one, once guarded


class _Terminated(BaseException):
    """SIGTERM, raised where the program was, so that cleanups run."""


def _raise_terminated(signal_number, frame):
    raise _Terminated()


def guard_parent():
    """End with the parent: SIGTERM when it dies, and no commit after it has.
    The parent is the process named by STEPWISE_PARENT_PID (stepwise report
    sets it), else the one that started this."""
    global _parent
    _parent = int(os.environ.get("STEPWISE_PARENT_PID", os.getppid()))
    try:
        PR_SET_PDEATHSIG = 1
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, int(signal.SIGTERM), 0, 0, 0)
    except (OSError, AttributeError):
        pass  # no prctl here: the check before each commit still holds
    if os.getppid() != _parent:  # it died before the request took: nothing to do
        sys.exit(f"{os.path.basename(sys.argv[0])}: the process that started it has ended")


def _parent_alive():
    return _parent is None or os.getppid() == _parent


def _current_umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


_umask = _current_umask()


def replace_atomically(path, write, mode="wb"):
    folder = os.path.dirname(path) or "."
    # SIGINT and SIGTERM wait while mkstemp makes the temporary: its Python
    # code runs on after the file exists, and a signal there (found by CI)
    # would raise before this function knows the name to remove.  Let through
    # inside the try, they raise where the except clause removes it.
    mask = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
    try:
        descriptor, temporary = tempfile.mkstemp(dir=folder, prefix="." + os.path.basename(path) + ".tmp-")
    except BaseException:
        signal.pthread_sigmask(signal.SIG_SETMASK, mask)
        raise
    try:
        signal.pthread_sigmask(signal.SIG_SETMASK, mask)
        # mkstemp makes it 0600; a figure is as readable as any file the user makes
        os.fchmod(descriptor, 0o666 & ~_umask)
        # Text as UTF-8 whatever the locale; a byte no path could decode (a folder
        # named with one) is written as a replacement, not a crash
        text = {} if "b" in mode else {"encoding": "utf-8", "errors": "replace"}
        with os.fdopen(descriptor, mode, **text) as file:
            write(file)
        if not _parent_alive():
            raise _Terminated()
        os.replace(temporary, path)
    except BaseException:
        if os.path.lexists(temporary):
            os.remove(temporary)
        raise


def end_by_signals(main):
    """Run main(); on SIGINT or SIGTERM end by that same signal after unwinding."""
    signal.signal(signal.SIGTERM, _raise_terminated)
    try:
        main()
    except (_Terminated, KeyboardInterrupt) as ended:
        number = signal.SIGTERM if isinstance(ended, _Terminated) else signal.SIGINT
        sys.stderr.write(f"\n{os.path.basename(sys.argv[0])}: ended by {signal.Signals(number).name}; "
                         "unfinished files removed\n")
        sys.stderr.flush()
        signal.signal(number, signal.SIG_DFL)
        os.kill(os.getpid(), number)
