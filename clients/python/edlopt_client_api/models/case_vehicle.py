from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.case_vehicle_aeroshell_jettison import CaseVehicleAeroshellJettison
from ..types import UNSET, Unset






T = TypeVar("T", bound="CaseVehicle")



@_attrs_define
class CaseVehicle:
    """ 
        Attributes:
            volume_m3 (float | Unset):
            lander_mass_kg (float | Unset):
            payload_mass_kg (float | Unset):
            aeroshell_areal_mass_kg_m2 (float | Unset):
            nose_radius_m (float | Unset): nose radius of the Sutton–Graves heat rate (m; default 0.5)
            aeroshell_jettison (CaseVehicleAeroshellJettison | Unset): when the aeroshell is dropped: at parachute
                deployment (the thesis, default) or after the landing state, carried through the parachute phase with its mass
                and zero-alpha drag (not for glide)
            engine_isp_s (float | Unset): specific impulse of the powered phase's engines (s; default 225; docs/model.md
                §12)
            engine_thrust_to_weight (float | Unset): full thrust over the engines' Earth weight (default 40)
            tank_mass_fraction (float | Unset): tank mass per kg of loaded propellant (default 0.10)
     """

    volume_m3: float | Unset = UNSET
    lander_mass_kg: float | Unset = UNSET
    payload_mass_kg: float | Unset = UNSET
    aeroshell_areal_mass_kg_m2: float | Unset = UNSET
    nose_radius_m: float | Unset = UNSET
    aeroshell_jettison: CaseVehicleAeroshellJettison | Unset = UNSET
    engine_isp_s: float | Unset = UNSET
    engine_thrust_to_weight: float | Unset = UNSET
    tank_mass_fraction: float | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        volume_m3 = self.volume_m3

        lander_mass_kg = self.lander_mass_kg

        payload_mass_kg = self.payload_mass_kg

        aeroshell_areal_mass_kg_m2 = self.aeroshell_areal_mass_kg_m2

        nose_radius_m = self.nose_radius_m

        aeroshell_jettison: str | Unset = UNSET
        if not isinstance(self.aeroshell_jettison, Unset):
            aeroshell_jettison = self.aeroshell_jettison.value


        engine_isp_s = self.engine_isp_s

        engine_thrust_to_weight = self.engine_thrust_to_weight

        tank_mass_fraction = self.tank_mass_fraction


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if volume_m3 is not UNSET:
            field_dict["volume_m3"] = volume_m3
        if lander_mass_kg is not UNSET:
            field_dict["lander_mass_kg"] = lander_mass_kg
        if payload_mass_kg is not UNSET:
            field_dict["payload_mass_kg"] = payload_mass_kg
        if aeroshell_areal_mass_kg_m2 is not UNSET:
            field_dict["aeroshell_areal_mass_kg_m2"] = aeroshell_areal_mass_kg_m2
        if nose_radius_m is not UNSET:
            field_dict["nose_radius_m"] = nose_radius_m
        if aeroshell_jettison is not UNSET:
            field_dict["aeroshell_jettison"] = aeroshell_jettison
        if engine_isp_s is not UNSET:
            field_dict["engine_isp_s"] = engine_isp_s
        if engine_thrust_to_weight is not UNSET:
            field_dict["engine_thrust_to_weight"] = engine_thrust_to_weight
        if tank_mass_fraction is not UNSET:
            field_dict["tank_mass_fraction"] = tank_mass_fraction

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        volume_m3 = d.pop("volume_m3", UNSET)

        lander_mass_kg = d.pop("lander_mass_kg", UNSET)

        payload_mass_kg = d.pop("payload_mass_kg", UNSET)

        aeroshell_areal_mass_kg_m2 = d.pop("aeroshell_areal_mass_kg_m2", UNSET)

        nose_radius_m = d.pop("nose_radius_m", UNSET)

        _aeroshell_jettison = d.pop("aeroshell_jettison", UNSET)
        aeroshell_jettison: CaseVehicleAeroshellJettison | Unset
        if isinstance(_aeroshell_jettison,  Unset):
            aeroshell_jettison = UNSET
        else:
            aeroshell_jettison = CaseVehicleAeroshellJettison(_aeroshell_jettison)




        engine_isp_s = d.pop("engine_isp_s", UNSET)

        engine_thrust_to_weight = d.pop("engine_thrust_to_weight", UNSET)

        tank_mass_fraction = d.pop("tank_mass_fraction", UNSET)

        case_vehicle = cls(
            volume_m3=volume_m3,
            lander_mass_kg=lander_mass_kg,
            payload_mass_kg=payload_mass_kg,
            aeroshell_areal_mass_kg_m2=aeroshell_areal_mass_kg_m2,
            nose_radius_m=nose_radius_m,
            aeroshell_jettison=aeroshell_jettison,
            engine_isp_s=engine_isp_s,
            engine_thrust_to_weight=engine_thrust_to_weight,
            tank_mass_fraction=tank_mass_fraction,
        )

        return case_vehicle

