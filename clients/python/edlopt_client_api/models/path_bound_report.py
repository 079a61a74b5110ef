from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.path_bound_report_formulation import PathBoundReportFormulation
from ..models.path_bound_report_unit import PathBoundReportUnit
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="PathBoundReport")



@_attrs_define
class PathBoundReport:
    """ Present when the case has a heat-rate (heat_rate_bound) or load (load_bound) bound. As QBoundReport, in the
    quantity's unit.

        Attributes:
            formulation (PathBoundReportFormulation):
            unit (PathBoundReportUnit):
            max_excess (float | None): largest value - bound over the bounded phases (<= 0 when met)
            multiplier_max_glide (float | None | Unset): largest augmented-Lagrangian multiplier of the glide bound
                (kg/(unit s))
            multiplier_max_parachute (float | None | Unset):
            penalty_parameter (float | None | Unset): rho (kg/(unit^2 s)) the solve ended with; null for the penalty
            lowest_peak (float | Unset): for a bound found unreachable: the lowest peak any iterate reached
     """

    formulation: PathBoundReportFormulation
    unit: PathBoundReportUnit
    max_excess: float | None
    multiplier_max_glide: float | None | Unset = UNSET
    multiplier_max_parachute: float | None | Unset = UNSET
    penalty_parameter: float | None | Unset = UNSET
    lowest_peak: float | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        formulation = self.formulation.value

        unit = self.unit.value

        max_excess: float | None
        max_excess = self.max_excess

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

        lowest_peak = self.lowest_peak


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "formulation": formulation,
            "unit": unit,
            "max_excess": max_excess,
        })
        if multiplier_max_glide is not UNSET:
            field_dict["multiplier_max_glide"] = multiplier_max_glide
        if multiplier_max_parachute is not UNSET:
            field_dict["multiplier_max_parachute"] = multiplier_max_parachute
        if penalty_parameter is not UNSET:
            field_dict["penalty_parameter"] = penalty_parameter
        if lowest_peak is not UNSET:
            field_dict["lowest_peak"] = lowest_peak

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        formulation = PathBoundReportFormulation(d.pop("formulation"))




        unit = PathBoundReportUnit(d.pop("unit"))




        def _parse_max_excess(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_excess = _parse_max_excess(d.pop("max_excess"))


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


        lowest_peak = d.pop("lowest_peak", UNSET)

        path_bound_report = cls(
            formulation=formulation,
            unit=unit,
            max_excess=max_excess,
            multiplier_max_glide=multiplier_max_glide,
            multiplier_max_parachute=multiplier_max_parachute,
            penalty_parameter=penalty_parameter,
            lowest_peak=lowest_peak,
        )


        path_bound_report.additional_properties = d
        return path_bound_report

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
