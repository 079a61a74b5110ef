from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="ResultSummaryMassKg")



@_attrs_define
class ResultSummaryMassKg:
    """ 
        Attributes:
            total (float | None):
            aeroshell (float | None):
            parachute (float | None):
            lander_or_payload (float | None):
            engines (float | None | Unset): glide_parachute_powered only (absent otherwise)
            tanks (float | None | Unset):
            propellant (float | None | Unset):
     """

    total: float | None
    aeroshell: float | None
    parachute: float | None
    lander_or_payload: float | None
    engines: float | None | Unset = UNSET
    tanks: float | None | Unset = UNSET
    propellant: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        total: float | None
        total = self.total

        aeroshell: float | None
        aeroshell = self.aeroshell

        parachute: float | None
        parachute = self.parachute

        lander_or_payload: float | None
        lander_or_payload = self.lander_or_payload

        engines: float | None | Unset
        if isinstance(self.engines, Unset):
            engines = UNSET
        else:
            engines = self.engines

        tanks: float | None | Unset
        if isinstance(self.tanks, Unset):
            tanks = UNSET
        else:
            tanks = self.tanks

        propellant: float | None | Unset
        if isinstance(self.propellant, Unset):
            propellant = UNSET
        else:
            propellant = self.propellant


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "total": total,
            "aeroshell": aeroshell,
            "parachute": parachute,
            "lander_or_payload": lander_or_payload,
        })
        if engines is not UNSET:
            field_dict["engines"] = engines
        if tanks is not UNSET:
            field_dict["tanks"] = tanks
        if propellant is not UNSET:
            field_dict["propellant"] = propellant

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_total(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        total = _parse_total(d.pop("total"))


        def _parse_aeroshell(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        aeroshell = _parse_aeroshell(d.pop("aeroshell"))


        def _parse_parachute(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        parachute = _parse_parachute(d.pop("parachute"))


        def _parse_lander_or_payload(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        lander_or_payload = _parse_lander_or_payload(d.pop("lander_or_payload"))


        def _parse_engines(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        engines = _parse_engines(d.pop("engines", UNSET))


        def _parse_tanks(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tanks = _parse_tanks(d.pop("tanks", UNSET))


        def _parse_propellant(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        propellant = _parse_propellant(d.pop("propellant", UNSET))


        result_summary_mass_kg = cls(
            total=total,
            aeroshell=aeroshell,
            parachute=parachute,
            lander_or_payload=lander_or_payload,
            engines=engines,
            tanks=tanks,
            propellant=propellant,
        )


        result_summary_mass_kg.additional_properties = d
        return result_summary_mass_kg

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
