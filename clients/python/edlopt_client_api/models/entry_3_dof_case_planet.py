from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.entry_3_dof_case_planet_name_type_1 import Entry3DofCasePlanetNameType1
from ..models.entry_3_dof_case_planet_name_type_2_type_1 import Entry3DofCasePlanetNameType2Type1
from ..models.entry_3_dof_case_planet_name_type_3_type_1 import Entry3DofCasePlanetNameType3Type1
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Entry3DofCasePlanet")



@_attrs_define
class Entry3DofCasePlanet:
    """ A named planet, a custom one (all three numbers), or a named one with fields overridden.

        Attributes:
            name (Entry3DofCasePlanetNameType1 | Entry3DofCasePlanetNameType2Type1 | Entry3DofCasePlanetNameType3Type1 |
                None | Unset):
            mu_m3_s2 (float | None | Unset):
            radius_m (float | None | Unset):
            rotation_rad_s (float | None | Unset):
     """

    name: Entry3DofCasePlanetNameType1 | Entry3DofCasePlanetNameType2Type1 | Entry3DofCasePlanetNameType3Type1 | None | Unset = UNSET
    mu_m3_s2: float | None | Unset = UNSET
    radius_m: float | None | Unset = UNSET
    rotation_rad_s: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        elif isinstance(self.name, Entry3DofCasePlanetNameType1):
            name = self.name.value
        elif isinstance(self.name, Entry3DofCasePlanetNameType2Type1):
            name = self.name.value
        elif isinstance(self.name, Entry3DofCasePlanetNameType3Type1):
            name = self.name.value
        else:
            name = self.name

        mu_m3_s2: float | None | Unset
        if isinstance(self.mu_m3_s2, Unset):
            mu_m3_s2 = UNSET
        else:
            mu_m3_s2 = self.mu_m3_s2

        radius_m: float | None | Unset
        if isinstance(self.radius_m, Unset):
            radius_m = UNSET
        else:
            radius_m = self.radius_m

        rotation_rad_s: float | None | Unset
        if isinstance(self.rotation_rad_s, Unset):
            rotation_rad_s = UNSET
        else:
            rotation_rad_s = self.rotation_rad_s


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if name is not UNSET:
            field_dict["name"] = name
        if mu_m3_s2 is not UNSET:
            field_dict["mu_m3_s2"] = mu_m3_s2
        if radius_m is not UNSET:
            field_dict["radius_m"] = radius_m
        if rotation_rad_s is not UNSET:
            field_dict["rotation_rad_s"] = rotation_rad_s

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_name(data: object) -> Entry3DofCasePlanetNameType1 | Entry3DofCasePlanetNameType2Type1 | Entry3DofCasePlanetNameType3Type1 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                name_type_1 = Entry3DofCasePlanetNameType1(data)



                return name_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, str):
                    raise TypeError()
                name_type_2_type_1 = Entry3DofCasePlanetNameType2Type1(data)



                return name_type_2_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, str):
                    raise TypeError()
                name_type_3_type_1 = Entry3DofCasePlanetNameType3Type1(data)



                return name_type_3_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Entry3DofCasePlanetNameType1 | Entry3DofCasePlanetNameType2Type1 | Entry3DofCasePlanetNameType3Type1 | None | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        def _parse_mu_m3_s2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        mu_m3_s2 = _parse_mu_m3_s2(d.pop("mu_m3_s2", UNSET))


        def _parse_radius_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        radius_m = _parse_radius_m(d.pop("radius_m", UNSET))


        def _parse_rotation_rad_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rotation_rad_s = _parse_rotation_rad_s(d.pop("rotation_rad_s", UNSET))


        entry_3_dof_case_planet = cls(
            name=name,
            mu_m3_s2=mu_m3_s2,
            radius_m=radius_m,
            rotation_rad_s=rotation_rad_s,
        )

        return entry_3_dof_case_planet

