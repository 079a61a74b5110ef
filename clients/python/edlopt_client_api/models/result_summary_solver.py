from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.result_summary_solver_alpha_box import ResultSummarySolverAlphaBox
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="ResultSummarySolver")



@_attrs_define
class ResultSummarySolver:
    """ 
        Attributes:
            step_s (float | None):
            direction (str):
            max_iterations (int):
            alpha_rate_weight (float | None | Unset): the alpha-rate regulariser weight used (kg s/rad^2; 0: none)
            alpha_box (ResultSummarySolverAlphaBox | Unset): how the alpha box was kept (results stored before it existed:
                active_set)
     """

    step_s: float | None
    direction: str
    max_iterations: int
    alpha_rate_weight: float | None | Unset = UNSET
    alpha_box: ResultSummarySolverAlphaBox | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        step_s: float | None
        step_s = self.step_s

        direction = self.direction

        max_iterations = self.max_iterations

        alpha_rate_weight: float | None | Unset
        if isinstance(self.alpha_rate_weight, Unset):
            alpha_rate_weight = UNSET
        else:
            alpha_rate_weight = self.alpha_rate_weight

        alpha_box: str | Unset = UNSET
        if not isinstance(self.alpha_box, Unset):
            alpha_box = self.alpha_box.value



        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "step_s": step_s,
            "direction": direction,
            "max_iterations": max_iterations,
        })
        if alpha_rate_weight is not UNSET:
            field_dict["alpha_rate_weight"] = alpha_rate_weight
        if alpha_box is not UNSET:
            field_dict["alpha_box"] = alpha_box

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_step_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        step_s = _parse_step_s(d.pop("step_s"))


        direction = d.pop("direction")

        max_iterations = d.pop("max_iterations")

        def _parse_alpha_rate_weight(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        alpha_rate_weight = _parse_alpha_rate_weight(d.pop("alpha_rate_weight", UNSET))


        _alpha_box = d.pop("alpha_box", UNSET)
        alpha_box: ResultSummarySolverAlphaBox | Unset
        if isinstance(_alpha_box,  Unset):
            alpha_box = UNSET
        else:
            alpha_box = ResultSummarySolverAlphaBox(_alpha_box)




        result_summary_solver = cls(
            step_s=step_s,
            direction=direction,
            max_iterations=max_iterations,
            alpha_rate_weight=alpha_rate_weight,
            alpha_box=alpha_box,
        )


        result_summary_solver.additional_properties = d
        return result_summary_solver

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
