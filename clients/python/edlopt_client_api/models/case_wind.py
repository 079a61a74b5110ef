from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.case_wind_direction import CaseWindDirection
from ..models.case_wind_profile import CaseWindProfile
from ..types import UNSET, Unset






T = TypeVar("T", bound="CaseWind")



@_attrs_define
class CaseWind:
    """ 
        Attributes:
            profile (CaseWindProfile | Unset):
            scale (float | Unset):
            direction (CaseWindDirection | Unset):
     """

    profile: CaseWindProfile | Unset = UNSET
    scale: float | Unset = UNSET
    direction: CaseWindDirection | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        profile: str | Unset = UNSET
        if not isinstance(self.profile, Unset):
            profile = self.profile.value


        scale = self.scale

        direction: str | Unset = UNSET
        if not isinstance(self.direction, Unset):
            direction = self.direction.value



        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if profile is not UNSET:
            field_dict["profile"] = profile
        if scale is not UNSET:
            field_dict["scale"] = scale
        if direction is not UNSET:
            field_dict["direction"] = direction

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        _profile = d.pop("profile", UNSET)
        profile: CaseWindProfile | Unset
        if isinstance(_profile,  Unset):
            profile = UNSET
        else:
            profile = CaseWindProfile(_profile)




        scale = d.pop("scale", UNSET)

        _direction = d.pop("direction", UNSET)
        direction: CaseWindDirection | Unset
        if isinstance(_direction,  Unset):
            direction = UNSET
        else:
            direction = CaseWindDirection(_direction)




        case_wind = cls(
            profile=profile,
            scale=scale,
            direction=direction,
        )

        return case_wind

