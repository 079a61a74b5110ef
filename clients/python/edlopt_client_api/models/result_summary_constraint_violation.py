from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="ResultSummaryConstraintViolation")



@_attrs_define
class ResultSummaryConstraintViolation:
    """ 
        Attributes:
            x_m (float | None):
            y_m (float | None):
            vx_mps (float | None):
            propellant_kg (float | None | Unset): glide_parachute_powered only: the propellant match m(t_s2) - m(0) - P (kg)
     """

    x_m: float | None
    y_m: float | None
    vx_mps: float | None
    propellant_kg: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        x_m: float | None
        x_m = self.x_m

        y_m: float | None
        y_m = self.y_m

        vx_mps: float | None
        vx_mps = self.vx_mps

        propellant_kg: float | None | Unset
        if isinstance(self.propellant_kg, Unset):
            propellant_kg = UNSET
        else:
            propellant_kg = self.propellant_kg


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "x_m": x_m,
            "y_m": y_m,
            "vx_mps": vx_mps,
        })
        if propellant_kg is not UNSET:
            field_dict["propellant_kg"] = propellant_kg

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_x_m(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        x_m = _parse_x_m(d.pop("x_m"))


        def _parse_y_m(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        y_m = _parse_y_m(d.pop("y_m"))


        def _parse_vx_mps(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        vx_mps = _parse_vx_mps(d.pop("vx_mps"))


        def _parse_propellant_kg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        propellant_kg = _parse_propellant_kg(d.pop("propellant_kg", UNSET))


        result_summary_constraint_violation = cls(
            x_m=x_m,
            y_m=y_m,
            vx_mps=vx_mps,
            propellant_kg=propellant_kg,
        )


        result_summary_constraint_violation.additional_properties = d
        return result_summary_constraint_violation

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
