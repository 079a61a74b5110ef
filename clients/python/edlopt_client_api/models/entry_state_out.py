from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="EntryStateOut")



@_attrs_define
class EntryStateOut:
    """ 
        Attributes:
            altitude_m (float):
            longitude_deg (float):
            latitude_deg (float):
            speed_mps (float):
            flight_path_deg (float):
            heading_deg (float):
     """

    altitude_m: float
    longitude_deg: float
    latitude_deg: float
    speed_mps: float
    flight_path_deg: float
    heading_deg: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        altitude_m = self.altitude_m

        longitude_deg = self.longitude_deg

        latitude_deg = self.latitude_deg

        speed_mps = self.speed_mps

        flight_path_deg = self.flight_path_deg

        heading_deg = self.heading_deg


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "altitude_m": altitude_m,
            "longitude_deg": longitude_deg,
            "latitude_deg": latitude_deg,
            "speed_mps": speed_mps,
            "flight_path_deg": flight_path_deg,
            "heading_deg": heading_deg,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        altitude_m = d.pop("altitude_m")

        longitude_deg = d.pop("longitude_deg")

        latitude_deg = d.pop("latitude_deg")

        speed_mps = d.pop("speed_mps")

        flight_path_deg = d.pop("flight_path_deg")

        heading_deg = d.pop("heading_deg")

        entry_state_out = cls(
            altitude_m=altitude_m,
            longitude_deg=longitude_deg,
            latitude_deg=latitude_deg,
            speed_mps=speed_mps,
            flight_path_deg=flight_path_deg,
            heading_deg=heading_deg,
        )


        entry_state_out.additional_properties = d
        return entry_state_out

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
