from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.q_bound_report_formulation import QBoundReportFormulation
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="QBoundReport")



@_attrs_define
class QBoundReport:
    """ Present when the case has a dynamic-pressure bound. How it was enforced and what that found.

        Attributes:
            formulation (QBoundReportFormulation):
            max_excess_pa (float | None): largest Q - Qmax over the bounded phases (Pa; <= 0 when met)
            multiplier_max_glide (float | None | Unset): largest augmented-Lagrangian multiplier of the glide bound (kg/(Pa
                s)); null for the penalty or without that bound
            multiplier_max_parachute (float | None | Unset):
            penalty_parameter (float | None | Unset): rho (kg/(Pa^2 s)) the solve ended with; null for the penalty
            lowest_peak_q_pa (float | Unset): for a bound found unreachable (status infeasible): the lowest peak Q any
                iterate reached (Pa)
     """

    formulation: QBoundReportFormulation
    max_excess_pa: float | None
    multiplier_max_glide: float | None | Unset = UNSET
    multiplier_max_parachute: float | None | Unset = UNSET
    penalty_parameter: float | None | Unset = UNSET
    lowest_peak_q_pa: float | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        formulation = self.formulation.value

        max_excess_pa: float | None
        max_excess_pa = self.max_excess_pa

        multiplier_max_glide: float | None | Unset
        if isinstance(self.multiplier_max_glide, Unset):
            multiplier_max_glide = UNSET
        else:
            multiplier_max_glide = self.multiplier_max_glide

        multiplier_max_parachute: float | None | Unset
        if isinstance(self.multiplier_max_parachute, Unset):
            multiplier_max_parachute = UNSET
        else:
            multiplier_max_parachute = self.multiplier_max_parachute

        penalty_parameter: float | None | Unset
        if isinstance(self.penalty_parameter, Unset):
            penalty_parameter = UNSET
        else:
            penalty_parameter = self.penalty_parameter

        lowest_peak_q_pa = self.lowest_peak_q_pa


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "formulation": formulation,
            "max_excess_pa": max_excess_pa,
        })
        if multiplier_max_glide is not UNSET:
            field_dict["multiplier_max_glide"] = multiplier_max_glide
        if multiplier_max_parachute is not UNSET:
            field_dict["multiplier_max_parachute"] = multiplier_max_parachute
        if penalty_parameter is not UNSET:
            field_dict["penalty_parameter"] = penalty_parameter
        if lowest_peak_q_pa is not UNSET:
            field_dict["lowest_peak_q_pa"] = lowest_peak_q_pa

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        formulation = QBoundReportFormulation(d.pop("formulation"))




        def _parse_max_excess_pa(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_excess_pa = _parse_max_excess_pa(d.pop("max_excess_pa"))


        def _parse_multiplier_max_glide(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        multiplier_max_glide = _parse_multiplier_max_glide(d.pop("multiplier_max_glide", UNSET))


        def _parse_multiplier_max_parachute(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        multiplier_max_parachute = _parse_multiplier_max_parachute(d.pop("multiplier_max_parachute", UNSET))


        def _parse_penalty_parameter(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        penalty_parameter = _parse_penalty_parameter(d.pop("penalty_parameter", UNSET))


        lowest_peak_q_pa = d.pop("lowest_peak_q_pa", UNSET)

        q_bound_report = cls(
            formulation=formulation,
            max_excess_pa=max_excess_pa,
            multiplier_max_glide=multiplier_max_glide,
            multiplier_max_parachute=multiplier_max_parachute,
            penalty_parameter=penalty_parameter,
            lowest_peak_q_pa=lowest_peak_q_pa,
        )


        q_bound_report.additional_properties = d
        return q_bound_report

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
