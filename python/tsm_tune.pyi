"""Type stubs of the tsm_tune extension module (README, "Python API").

Installed next to the module, so that editors complete and type checkers check calls;
python/tests/test_stubs.py checks that every public name of the module is here and every name
here is the module's.
"""
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

FloatArray = npt.NDArray[np.float64]
Progress = Callable[[int, int, str], None]

class Error(Exception):
    """Base of tsm_tune's errors."""

class InputError(Error, ValueError):
    """Bad input (the CLI's exit 2); .field names it."""
    field: str

class SpecError(InputError):
    """A bad problem spec or gains file; .file and .json_path name the value."""
    file: str
    json_path: str

class OutputError(Error, OSError):
    """An output that cannot be written (exit 2)."""

class InfeasibleError(Error):
    """No gains of the search box meet the analytic bounds (exit 3)."""

class NotFoundError(Error):
    """The search found no gains meeting every constraint (exit 4)."""

class Spec:
    """A validated problem spec (README, "Writing a spec")."""
    @staticmethod
    def load(path: str) -> "Spec": ...
    @staticmethod
    def from_dict(d: Dict[str, Any], file: str = "<dict>") -> "Spec": ...
    def to_dict(self) -> Dict[str, Any]: ...
    @property
    def name(self) -> str: ...
    @property
    def file(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def law(self) -> str: ...
    @property
    def warnings(self) -> List[str]: ...

class Gains:
    """A gains file's content (tsm-tune SPEC.json writes one)."""
    @staticmethod
    def load(path: str) -> "Gains": ...
    @staticmethod
    def from_dict(d: Dict[str, Any], source: str = "<dict>") -> "Gains": ...
    def save(self, path: str) -> None: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def export(self, format: str, spec: Optional[Spec] = None, name: str = "") -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def law(self) -> str: ...
    @property
    def values(self) -> Dict[str, FloatArray]: ...

class Result:
    """One closed-loop run: arrays of n_steps rows (x n_joints) and the metrics."""
    @property
    def law(self) -> str: ...
    @property
    def t(self) -> FloatArray: ...
    @property
    def metrics(self) -> Dict[str, Any]: ...
    @property
    def q(self) -> FloatArray: ...
    @property
    def qdot(self) -> FloatArray: ...
    @property
    def q_d(self) -> FloatArray: ...
    @property
    def qdot_d(self) -> FloatArray: ...
    @property
    def q_error(self) -> FloatArray: ...
    @property
    def qdot_error(self) -> FloatArray: ...
    @property
    def s(self) -> FloatArray: ...
    @property
    def tau_cmd(self) -> FloatArray: ...
    @property
    def tau(self) -> FloatArray: ...
    @property
    def disturbance(self) -> FloatArray: ...

class Study:
    """A finished robustness study."""
    @property
    def summary(self) -> Dict[str, Any]: ...
    @property
    def records(self) -> np.ndarray: ...
    @property
    def samples(self) -> List[Dict[str, Any]]: ...
    @property
    def variants(self) -> List[str]: ...
    @property
    def output(self) -> Optional[str]: ...
    @property
    def rejected(self) -> List[Dict[str, Any]]: ...

class Falsification:
    """The worst case a falsification found."""
    @property
    def margin(self) -> float: ...
    @property
    def worst(self) -> Dict[str, Any]: ...
    @property
    def summary(self) -> Dict[str, Any]: ...
    @property
    def history(self) -> List[float]: ...
    @property
    def output(self) -> Optional[str]: ...

def analyze(spec: Spec, gains: Optional[Gains] = None, entry: bool = True) -> Dict[str, Any]: ...
def simulate(
    spec: Spec,
    gains: Optional[Gains] = None,
    law: Optional[str] = None,
    engine: Optional[str] = None,
    check_convergence: bool = False,
    scenario: Union[str, Dict[str, Any], None] = None,
) -> Result: ...
def tune(
    spec: Spec,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
    progress: Optional[Progress] = None,
) -> Gains: ...
def robust(
    spec: Spec,
    gains: Optional[Gains] = None,
    samples: Optional[int] = None,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
    compare: Sequence[Gains] = (),
    engines: Sequence[str] = (),
    output: Optional[str] = None,
    progress: Optional[Progress] = None,
) -> Study: ...
def rates(
    spec: Spec,
    gains: Optional[Gains] = None,
    rates: Optional[Sequence[float]] = None,
    certificate: bool = True,
    threads: Optional[int] = None,
    output: Optional[str] = None,
    progress: Optional[Progress] = None,
) -> Dict[str, Any]: ...
def merge(
    dirs: Sequence[str],
    output: str,
    spec: Spec,
    gains: Optional[Gains] = None,
    samples: Optional[int] = None,
    seed: Optional[int] = None,
    compare: Sequence[Gains] = (),
    engines: Sequence[str] = (),
    verify: int = 8,
    threads: Optional[int] = None,
) -> Study: ...
def pareto(
    spec: Spec,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
    output: Optional[str] = None,
    progress: Optional[Progress] = None,
) -> Dict[str, Any]: ...
def pick(
    front: str,
    knee: bool = False,
    index: Optional[int] = None,
    max: Mapping[str, float] = ...,
    output: Optional[str] = None,
) -> Gains: ...
def falsify(
    spec: Spec,
    gains: Optional[Gains] = None,
    budget: int = 1000,
    seed: int = 1,
    family: str = "piecewise_constant",
    segments: int = 8,
    compare_random: bool = True,
    random_samples: int = 0,
    threads: Optional[int] = None,
    output: Optional[str] = None,
    progress: Optional[Progress] = None,
) -> Falsification: ...
def identify(spec: str, output: str) -> Dict[str, Any]: ...
def excite(
    spec: str,
    output: str,
    seed: Optional[int] = None,
    progress: Optional[Progress] = None,
) -> Dict[str, Any]: ...
