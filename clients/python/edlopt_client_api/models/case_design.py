from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.case_design_fixed_item import CaseDesignFixedItem
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="CaseDesign")



@_attrs_define
class CaseDesign:
    """ 
        Attributes:
            cone_half_angle_deg (float | Unset):
            parachute_diameter_m (float | Unset):
            switch_time_s (float | Unset):
            ignition_time_s (float | Unset): glide_parachute_powered only: first guess of t_s2, engine ignition and
                parachute cut, after switch_time_s (default -15)
            max_thrust_n (float | Unset): glide_parachute_powered only: first guess of the full thrust (N; default 15000)
            propellant_mass_kg (float | Unset): glide_parachute_powered only: first guess of the loaded propellant (kg;
                default what the first-guess throttle burns)
            fixed (list[CaseDesignFixedItem] | Unset):
     """

    cone_half_angle_deg: float | Unset = UNSET
    parachute_diameter_m: float | Unset = UNSET
    switch_time_s: float | Unset = UNSET
    ignition_time_s: float | Unset = UNSET
    max_thrust_n: float | Unset = UNSET
    propellant_mass_kg: float | Unset = UNSET
    fixed: list[CaseDesignFixedItem] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        cone_half_angle_deg = self.cone_half_angle_deg

        parachute_diameter_m = self.parachute_diameter_m

        switch_time_s = self.switch_time_s

        ignition_time_s = self.ignition_time_s

        max_thrust_n = self.max_thrust_n

        propellant_mass_kg = self.propellant_mass_kg

        fixed: list[str] | Unset = UNSET
        if not isinstance(self.fixed, Unset):
            fixed = []
            for fixed_item_data in self.fixed:
                fixed_item = fixed_item_data.value
                fixed.append(fixed_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if cone_half_angle_deg is not UNSET:
            field_dict["cone_half_angle_deg"] = cone_half_angle_deg
        if parachute_diameter_m is not UNSET:
            field_dict["parachute_diameter_m"] = parachute_diameter_m
        if switch_time_s is not UNSET:
            field_dict["switch_time_s"] = switch_time_s
        if ignition_time_s is not UNSET:
            field_dict["ignition_time_s"] = ignition_time_s
        if max_thrust_n is not UNSET:
            field_dict["max_thrust_n"] = max_thrust_n
        if propellant_mass_kg is not UNSET:
            field_dict["propellant_mass_kg"] = propellant_mass_kg
        if fixed is not UNSET:
            field_dict["fixed"] = fixed

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        cone_half_angle_deg = d.pop("cone_half_angle_deg", UNSET)

        parachute_diameter_m = d.pop("parachute_diameter_m", UNSET)

        switch_time_s = d.pop("switch_time_s", UNSET)

        ignition_time_s = d.pop("ignition_time_s", UNSET)

        max_thrust_n = d.pop("max_thrust_n", UNSET)

        propellant_mass_kg = d.pop("propellant_mass_kg", UNSET)

        _fixed = d.pop("fixed", UNSET)
        fixed: list[CaseDesignFixedItem] | Unset = UNSET
        if _fixed is not UNSET:
            fixed = []
            for fixed_item_data in _fixed:
                fixed_item = CaseDesignFixedItem(fixed_item_data)



                fixed.append(fixed_item)


        case_design = cls(
            cone_half_angle_deg=cone_half_angle_deg,
            parachute_diameter_m=parachute_diameter_m,
            switch_time_s=switch_time_s,
            ignition_time_s=ignition_time_s,
            max_thrust_n=max_thrust_n,
            propellant_mass_kg=propellant_mass_kg,
            fixed=fixed,
        )

        return case_design

