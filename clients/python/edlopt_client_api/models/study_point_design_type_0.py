from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="StudyPointDesignType0")



@_attrs_define
class StudyPointDesignType0:
    """ 
        Attributes:
            cone_half_angle_deg (float | None | Unset):
            parachute_diameter_m (float | None | Unset):
            switch_time_s (float | None | Unset):
     """

    cone_half_angle_deg: float | None | Unset = UNSET
    parachute_diameter_m: float | None | Unset = UNSET
    switch_time_s: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        cone_half_angle_deg: float | None | Unset
        if isinstance(self.cone_half_angle_deg, Unset):
            cone_half_angle_deg = UNSET
        else:
            cone_half_angle_deg = self.cone_half_angle_deg

        parachute_diameter_m: float | None | Unset
        if isinstance(self.parachute_diameter_m, Unset):
            parachute_diameter_m = UNSET
        else:
            parachute_diameter_m = self.parachute_diameter_m

        switch_time_s: float | None | Unset
        if isinstance(self.switch_time_s, Unset):
            switch_time_s = UNSET
        else:
            switch_time_s = self.switch_time_s


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
        })
        if cone_half_angle_deg is not UNSET:
            field_dict["cone_half_angle_deg"] = cone_half_angle_deg
        if parachute_diameter_m is not UNSET:
            field_dict["parachute_diameter_m"] = parachute_diameter_m
        if switch_time_s is not UNSET:
            field_dict["switch_time_s"] = switch_time_s

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_cone_half_angle_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        cone_half_angle_deg = _parse_cone_half_angle_deg(d.pop("cone_half_angle_deg", UNSET))


        def _parse_parachute_diameter_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        parachute_diameter_m = _parse_parachute_diameter_m(d.pop("parachute_diameter_m", UNSET))


        def _parse_switch_time_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        switch_time_s = _parse_switch_time_s(d.pop("switch_time_s", UNSET))


        study_point_design_type_0 = cls(
            cone_half_angle_deg=cone_half_angle_deg,
            parachute_diameter_m=parachute_diameter_m,
            switch_time_s=switch_time_s,
        )


        study_point_design_type_0.additional_properties = d
        return study_point_design_type_0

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
