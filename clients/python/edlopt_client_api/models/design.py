from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Design")



@_attrs_define
class Design:
    """ 
        Attributes:
            cone_half_angle_deg (float | None):
            parachute_diameter_m (float | None):
            switch_time_s (float | None):
            ignition_time_s (float | None | Unset): glide_parachute_powered only (absent otherwise)
            max_thrust_n (float | None | Unset):
            propellant_mass_kg (float | None | Unset):
     """

    cone_half_angle_deg: float | None
    parachute_diameter_m: float | None
    switch_time_s: float | None
    ignition_time_s: float | None | Unset = UNSET
    max_thrust_n: float | None | Unset = UNSET
    propellant_mass_kg: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        cone_half_angle_deg: float | None
        cone_half_angle_deg = self.cone_half_angle_deg

        parachute_diameter_m: float | None
        parachute_diameter_m = self.parachute_diameter_m

        switch_time_s: float | None
        switch_time_s = self.switch_time_s

        ignition_time_s: float | None | Unset
        if isinstance(self.ignition_time_s, Unset):
            ignition_time_s = UNSET
        else:
            ignition_time_s = self.ignition_time_s

        max_thrust_n: float | None | Unset
        if isinstance(self.max_thrust_n, Unset):
            max_thrust_n = UNSET
        else:
            max_thrust_n = self.max_thrust_n

        propellant_mass_kg: float | None | Unset
        if isinstance(self.propellant_mass_kg, Unset):
            propellant_mass_kg = UNSET
        else:
            propellant_mass_kg = self.propellant_mass_kg


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "cone_half_angle_deg": cone_half_angle_deg,
            "parachute_diameter_m": parachute_diameter_m,
            "switch_time_s": switch_time_s,
        })
        if ignition_time_s is not UNSET:
            field_dict["ignition_time_s"] = ignition_time_s
        if max_thrust_n is not UNSET:
            field_dict["max_thrust_n"] = max_thrust_n
        if propellant_mass_kg is not UNSET:
            field_dict["propellant_mass_kg"] = propellant_mass_kg

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_cone_half_angle_deg(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        cone_half_angle_deg = _parse_cone_half_angle_deg(d.pop("cone_half_angle_deg"))


        def _parse_parachute_diameter_m(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        parachute_diameter_m = _parse_parachute_diameter_m(d.pop("parachute_diameter_m"))


        def _parse_switch_time_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        switch_time_s = _parse_switch_time_s(d.pop("switch_time_s"))


        def _parse_ignition_time_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        ignition_time_s = _parse_ignition_time_s(d.pop("ignition_time_s", UNSET))


        def _parse_max_thrust_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_thrust_n = _parse_max_thrust_n(d.pop("max_thrust_n", UNSET))


        def _parse_propellant_mass_kg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        propellant_mass_kg = _parse_propellant_mass_kg(d.pop("propellant_mass_kg", UNSET))


        design = cls(
            cone_half_angle_deg=cone_half_angle_deg,
            parachute_diameter_m=parachute_diameter_m,
            switch_time_s=switch_time_s,
            ignition_time_s=ignition_time_s,
            max_thrust_n=max_thrust_n,
            propellant_mass_kg=propellant_mass_kg,
        )


        design.additional_properties = d
        return design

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
