# Type stubs of the extension module intrinsic_parameterization._core
# (docstrings: help(intrinsic_parameterization.parameterize) etc.).
from typing import Any, Callable, Dict, List, Literal, Optional, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

Energy = Literal["harmonic", "conformal", "symmetric_dirichlet", "arap"]
stop_granularity: str

class Result:
    """The result of parameterize(); arrays are built on each access."""
    @property
    def uv(self) -> npt.NDArray[np.float64]:
        """(n, 2) UVs, affine on the intrinsic faces (render `subdivision`)."""
    @property
    def energy(self) -> float: ...
    @property
    def raw_energy(self) -> float: ...
    @property
    def uv_area(self) -> float: ...
    @property
    def energy_name(self) -> str: ...
    @property
    def inverted_triangles(self) -> int: ...
    @property
    def degenerate_uv_triangles(self) -> int: ...
    @property
    def status(self) -> str:
        """"ok" or "inverted_result"."""
    @property
    def message(self) -> str: ...
    @property
    def baseline_energy(self) -> Optional[float]: ...
    @property
    def baseline_seconds(self) -> Optional[float]: ...
    @property
    def triangulation(self) -> Dict[str, npt.NDArray[Any]]:
        """faces (k, 3), edges (e, 2), edge_lengths (e,)."""
    @property
    def triangulation_changed(self) -> bool: ...
    @property
    def subdivision(self) -> Optional[Dict[str, Any]]:
        """V, F, UV, input_face, barycentric, is_common_subdivision."""
    @property
    def iterations(self) -> List[Dict[str, Union[int, float, bool]]]: ...
    @property
    def timings(self) -> Dict[str, float]: ...
    @property
    def stats(self) -> Dict[str, Any]:
        """The dictionary of the command-line tool's stats.json."""

@overload
def read_mesh(
    path: str, return_index: Literal[False] = ..., strict: bool = ..., allow_degenerate: bool = ...,
    require_disk: bool = ...
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]: ...
@overload
def read_mesh(
    path: str, return_index: Literal[True], strict: bool = ..., allow_degenerate: bool = ...,
    require_disk: bool = ...
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int64], npt.NDArray[np.int64]]: ...
def parameterize(
    V: npt.ArrayLike,
    F: npt.ArrayLike,
    energy: Energy = "symmetric_dirichlet",
    flips: bool = True,
    init: Optional[Literal["input", "delaunay"]] = None,
    order: Literal["queue", "greedy", "random"] = "queue",
    seed: Optional[int] = None,
    flip_every: Optional[int] = None,
    first_flip_decrease: Optional[float] = None,
    warm_flip_every: Optional[int] = None,
    max_outer: Optional[int] = None,
    min_flip_gain: Optional[float] = None,
    compare_baseline: bool = False,
    max_iterations: Optional[int] = None,
    tolerance: Optional[float] = None,
    allow_degenerate: bool = False,
    common_subdivision: bool = True,
    progress: Optional[Callable[[Dict[str, Any]], None]] = None,
    injective: Optional[bool] = None,
    time_limit: float = 0.0,
    threads: int = 0,
    blas_threads: int = 1,
) -> Result: ...
def write_parameterization(result: Result, directory: str, uv_scale: str = ...) -> Dict[str, Any]: ...

class Atlas:
    """The result of parameterize_atlas(); arrays are built on each access."""
    @property
    def ok(self) -> bool: ...
    @property
    def message(self) -> str: ...
    @property
    def components(self) -> List[Dict[str, Any]]:
        """faces, genus, boundary_loops, topology, cut_edges per component."""
    @property
    def seam_edges(self) -> int: ...
    @property
    def seam_length(self) -> float: ...
    @property
    def uv_scale(self) -> float: ...
    @property
    def charts(self) -> List[Dict[str, Any]]:
        """component, packed, status, message, energy, flips, inverted_triangles, F,
        input_vertex, input_face, uv (packed)."""
    @property
    def textured(self) -> Dict[str, npt.NDArray[Any]]:
        """V, F, UV, chart_of_face of the textured mesh of all packed charts."""
    @property
    def stats(self) -> Dict[str, Any]:
        """The dictionary of the atlas's stats.json."""

def parameterize_atlas(
    V: npt.ArrayLike,
    F: npt.ArrayLike,
    energy: Energy = "symmetric_dirichlet",
    seams: Optional[npt.ArrayLike] = None,
    flips: bool = True,
    gutter_px: float = 2.0,
    texture_size: int = 1024,
    fit_unit_square: bool = True,
    max_iterations: Optional[int] = None,
    tolerance: Optional[float] = None,
    allow_degenerate: bool = False,
    time_limit: float = 0.0,
    threads: int = 0,
    blas_threads: int = 1,
) -> Atlas: ...
def write_atlas(atlas: Atlas, directory: str) -> Dict[str, Any]: ...
