from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Entry3DofCaseSolver")



@_attrs_define
class Entry3DofCaseSolver:
    """ 
        Attributes:
            max_iterations (int | None | Unset):
            step_s (float | None | Unset): the RK4 step (s), a whole fraction of node_interval_s
            time_limit_s (float | None | Unset): wall seconds before the job stops (within the server's --max-job-seconds)
     """

    max_iterations: int | None | Unset = UNSET
    step_s: float | None | Unset = UNSET
    time_limit_s: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        max_iterations: int | None | Unset
        if isinstance(self.max_iterations, Unset):
            max_iterations = UNSET
        else:
            max_iterations = self.max_iterations

        step_s: float | None | Unset
        if isinstance(self.step_s, Unset):
            step_s = UNSET
        else:
            step_s = self.step_s

        time_limit_s: float | None | Unset
        if isinstance(self.time_limit_s, Unset):
            time_limit_s = UNSET
        else:
            time_limit_s = self.time_limit_s


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if max_iterations is not UNSET:
            field_dict["max_iterations"] = max_iterations
        if step_s is not UNSET:
            field_dict["step_s"] = step_s
        if time_limit_s is not UNSET:
            field_dict["time_limit_s"] = time_limit_s

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_max_iterations(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        max_iterations = _parse_max_iterations(d.pop("max_iterations", UNSET))


        def _parse_step_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        step_s = _parse_step_s(d.pop("step_s", UNSET))


        def _parse_time_limit_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        time_limit_s = _parse_time_limit_s(d.pop("time_limit_s", UNSET))


        entry_3_dof_case_solver = cls(
            max_iterations=max_iterations,
            step_s=step_s,
            time_limit_s=time_limit_s,
        )

        return entry_3_dof_case_solver

