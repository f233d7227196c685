"""An FMU in fmpy's FMU2Slave, variables by name, its logger messages kept.

fmpy formats an FMU's variadic logger message in a native proxy (``fmpy.logging``) before a
Python logger sees it. That proxy keeps *one* Python logger per process (a static pointer set
by every ``addLoggerProxy`` call), and every FMU that fmpy instantiates with its default
callbacks logs through it too. A logger that belongs to one ``Slave`` and is freed with it
leaves the pointer dangling: the next FMU of the process that logs calls freed memory and the
process dies in ``fmi2DoStep``. So there is one logger here, made once and kept for the life of
the process; it routes each message by instance name to the ``Slave`` that owns the name and
passes every other message to fmpy's own printer, as fmpy's default callbacks would.
"""

from __future__ import annotations

from ctypes import byref
from pathlib import Path
from typing import Sequence

from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi1 import printLogMessage
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
from fmpy.logging import addLoggerProxy

# instance name (bytes, as the FMU passes it) -> the message list of the Slave that owns it
_ROUTES: dict[bytes, list[str]] = {}


def _route(env, name, status, category, message):
    messages = _ROUTES.get(name)
    if messages is None:
        printLogMessage(env, name, status, category, message)
    else:
        messages.append(message.decode(errors="replace"))


# module level on purpose: the native proxy may call it until the process ends
_LOGGER = fmi2CallbackLoggerTYPE(_route)


class Slave:
    """An FMU in fmpy's FMU2Slave, instantiated with logging on, set up at t = 0.

    ``messages`` collects what the FMU logs under this instance's name. Instance names must be
    unique among the open Slaves of a process."""

    def __init__(self, path: Path | str, name: str):
        key = name.encode("utf-8")
        if key in _ROUTES:
            raise ValueError(f"instance name {name!r} is already used by an open Slave")
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages: list[str] = []
        self._key = key
        _ROUTES[key] = self.messages
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = _LOGGER
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))
        try:
            self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=extract(str(path)),
                                 modelIdentifier=self.md.coSimulation.modelIdentifier,
                                 instanceName=name)
            self.fmu.instantiate(callbacks=self.callbacks, loggingOn=True)
            self.fmu.setupExperiment(startTime=0.0)
        except BaseException:
            del _ROUTES[key]
            raise
        self._open = True

    def get(self, names: Sequence[str]) -> list[float]:
        return self.fmu.getReal([self.vr[n] for n in names])

    def set(self, names: Sequence[str], values) -> None:
        self.fmu.setReal([self.vr[n] for n in names], list(values))

    def close(self) -> None:
        """Terminate and free the instance (once); later messages of the name go to fmpy."""
        if self._open:
            try:
                self.fmu.terminate()
            finally:
                self.free()

    def free(self) -> None:
        """Free the instance without terminating it (once), as after an fmi2Error."""
        if not self._open:
            return
        self._open = False
        try:
            self.fmu.freeInstance()
        finally:
            _ROUTES.pop(self._key, None)
