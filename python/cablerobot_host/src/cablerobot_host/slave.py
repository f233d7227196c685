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

from ctypes import Array, byref
from pathlib import Path
from typing import Sequence

from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi1 import printLogMessage
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Real, fmi2True,
                       fmi2ValueReference)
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

    def real_io(self, inputs: Sequence[str], outputs: Sequence[str]) -> RealIO:
        """A set-step-get cycle for these Real inputs and outputs, through arrays made once."""
        return RealIO(self, inputs, outputs)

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


class RealIO:
    """fmi2SetReal, fmi2DoStep and fmi2GetReal for fixed lists of Real variables, through
    ctypes arrays made once.

    fmpy's ``setReal`` and ``getReal`` build new ctypes arrays from their lists at every call;
    at 10 ms communication steps that costs more than the robot's own step
    (``scripts/bench_fmpy.py``). This calls the same FMI functions through fmpy's FMU2Slave
    (whose wrappers still check every status and raise on an error), with the value
    references and the values in arrays reused from step to step."""

    def __init__(self, slave: Slave, inputs: Sequence[str], outputs: Sequence[str]):
        fmu = slave.fmu
        self._c = fmu.component
        self._set, self._do, self._get = fmu.fmi2SetReal, fmu.fmi2DoStep, fmu.fmi2GetReal
        self._n_in, self._n_out = len(inputs), len(outputs)
        self._vin = (fmi2ValueReference * self._n_in)(*[slave.vr[n] for n in inputs])
        self._vout = (fmi2ValueReference * self._n_out)(*[slave.vr[n] for n in outputs])
        self._x = (fmi2Real * self._n_in)()
        #: the outputs after the last step, in the order given (overwritten by each step)
        self.y: Array = (fmi2Real * self._n_out)()

    def step(self, t: float, h: float, values: Sequence[float]) -> Array:
        """Set the inputs to ``values``, step from ``t`` by ``h``, read the outputs into ``y``."""
        if len(values) != self._n_in:
            raise ValueError(f"{len(values)} input values for {self._n_in} inputs")
        self._x[:] = values
        self._set(self._c, self._vin, self._n_in, self._x)
        self._do(self._c, t, h, fmi2True)
        self._get(self._c, self._vout, self._n_out, self.y)
        return self.y
