from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="EntryIteration")



@_attrs_define
class EntryIteration:
    """ An `entry_3dof` iteration's own fields (absent for planar jobs). Its shared fields: `cost` the SQP's minimised value
    (the scaled objective with the regulariser and the augmented-Lagrangian terms), `psi_norm` the largest terminal miss
    in tolerances, `step_scale` the line search's step.

        Attributes:
            round_ (int): the augmented-Lagrangian round, from 0: one per update of the path bounds' and rate limits'
                multipliers
            objective_value (float | None): the objective at the iterate, in the result's `objective_unit`, without penalty
                or regulariser
            max_violation_in_tolerances (float | None): the largest terminal miss in tolerances (at most 1: every target
                met)
            step_norm_rad (float | None): the QP step's largest component (rad); stationary below the step tolerance
            bound_excess (float | None): the largest excess of a path bound or rate limit as a share of it, measured at the
                end of the previous round; null in the first round and without path bounds or rate limits
     """

    round_: int
    objective_value: float | None
    max_violation_in_tolerances: float | None
    step_norm_rad: float | None
    bound_excess: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        round_ = self.round_

        objective_value: float | None
        objective_value = self.objective_value

        max_violation_in_tolerances: float | None
        max_violation_in_tolerances = self.max_violation_in_tolerances

        step_norm_rad: float | None
        step_norm_rad = self.step_norm_rad

        bound_excess: float | None
        bound_excess = self.bound_excess


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "round": round_,
            "objective_value": objective_value,
            "max_violation_in_tolerances": max_violation_in_tolerances,
            "step_norm_rad": step_norm_rad,
            "bound_excess": bound_excess,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        round_ = d.pop("round")

        def _parse_objective_value(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        objective_value = _parse_objective_value(d.pop("objective_value"))


        def _parse_max_violation_in_tolerances(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_violation_in_tolerances = _parse_max_violation_in_tolerances(d.pop("max_violation_in_tolerances"))


        def _parse_step_norm_rad(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        step_norm_rad = _parse_step_norm_rad(d.pop("step_norm_rad"))


        def _parse_bound_excess(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        bound_excess = _parse_bound_excess(d.pop("bound_excess"))


        entry_iteration = cls(
            round_=round_,
            objective_value=objective_value,
            max_violation_in_tolerances=max_violation_in_tolerances,
            step_norm_rad=step_norm_rad,
            bound_excess=bound_excess,
        )


        entry_iteration.additional_properties = d
        return entry_iteration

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
