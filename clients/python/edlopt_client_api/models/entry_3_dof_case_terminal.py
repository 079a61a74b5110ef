from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.entry_target import EntryTarget





T = TypeVar("T", bound="Entry3DofCaseTerminal")



@_attrs_define
class Entry3DofCaseTerminal:
    """ Targets for any subset of the state; the `stop` field's is the stopping condition.

        Attributes:
            altitude_m (EntryTarget | Unset):
            longitude_deg (EntryTarget | Unset):
            latitude_deg (EntryTarget | Unset):
            speed_mps (EntryTarget | Unset):
            flight_path_deg (EntryTarget | Unset):
            heading_deg (EntryTarget | Unset):
     """

    altitude_m: EntryTarget | Unset = UNSET
    longitude_deg: EntryTarget | Unset = UNSET
    latitude_deg: EntryTarget | Unset = UNSET
    speed_mps: EntryTarget | Unset = UNSET
    flight_path_deg: EntryTarget | Unset = UNSET
    heading_deg: EntryTarget | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.entry_target import EntryTarget # noqa: PLC0415
        altitude_m: dict[str, Any] | Unset = UNSET
        if not isinstance(self.altitude_m, Unset):
            altitude_m = self.altitude_m.to_dict()

        longitude_deg: dict[str, Any] | Unset = UNSET
        if not isinstance(self.longitude_deg, Unset):
            longitude_deg = self.longitude_deg.to_dict()

        latitude_deg: dict[str, Any] | Unset = UNSET
        if not isinstance(self.latitude_deg, Unset):
            latitude_deg = self.latitude_deg.to_dict()

        speed_mps: dict[str, Any] | Unset = UNSET
        if not isinstance(self.speed_mps, Unset):
            speed_mps = self.speed_mps.to_dict()

        flight_path_deg: dict[str, Any] | Unset = UNSET
        if not isinstance(self.flight_path_deg, Unset):
            flight_path_deg = self.flight_path_deg.to_dict()

        heading_deg: dict[str, Any] | Unset = UNSET
        if not isinstance(self.heading_deg, Unset):
            heading_deg = self.heading_deg.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if altitude_m is not UNSET:
            field_dict["altitude_m"] = altitude_m
        if longitude_deg is not UNSET:
            field_dict["longitude_deg"] = longitude_deg
        if latitude_deg is not UNSET:
            field_dict["latitude_deg"] = latitude_deg
        if speed_mps is not UNSET:
            field_dict["speed_mps"] = speed_mps
        if flight_path_deg is not UNSET:
            field_dict["flight_path_deg"] = flight_path_deg
        if heading_deg is not UNSET:
            field_dict["heading_deg"] = heading_deg

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.entry_target import EntryTarget # noqa: PLC0415
        d = dict(src_dict)
        _altitude_m = d.pop("altitude_m", UNSET)
        altitude_m: EntryTarget | Unset
        if isinstance(_altitude_m,  Unset):
            altitude_m = UNSET
        else:
            altitude_m = EntryTarget.from_dict(_altitude_m)




        _longitude_deg = d.pop("longitude_deg", UNSET)
        longitude_deg: EntryTarget | Unset
        if isinstance(_longitude_deg,  Unset):
            longitude_deg = UNSET
        else:
            longitude_deg = EntryTarget.from_dict(_longitude_deg)




        _latitude_deg = d.pop("latitude_deg", UNSET)
        latitude_deg: EntryTarget | Unset
        if isinstance(_latitude_deg,  Unset):
            latitude_deg = UNSET
        else:
            latitude_deg = EntryTarget.from_dict(_latitude_deg)




        _speed_mps = d.pop("speed_mps", UNSET)
        speed_mps: EntryTarget | Unset
        if isinstance(_speed_mps,  Unset):
            speed_mps = UNSET
        else:
            speed_mps = EntryTarget.from_dict(_speed_mps)




        _flight_path_deg = d.pop("flight_path_deg", UNSET)
        flight_path_deg: EntryTarget | Unset
        if isinstance(_flight_path_deg,  Unset):
            flight_path_deg = UNSET
        else:
            flight_path_deg = EntryTarget.from_dict(_flight_path_deg)




        _heading_deg = d.pop("heading_deg", UNSET)
        heading_deg: EntryTarget | Unset
        if isinstance(_heading_deg,  Unset):
            heading_deg = UNSET
        else:
            heading_deg = EntryTarget.from_dict(_heading_deg)




        entry_3_dof_case_terminal = cls(
            altitude_m=altitude_m,
            longitude_deg=longitude_deg,
            latitude_deg=latitude_deg,
            speed_mps=speed_mps,
            flight_path_deg=flight_path_deg,
            heading_deg=heading_deg,
        )

        return entry_3_dof_case_terminal

