from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="EntryResultTrajectory")



@_attrs_define
class EntryResultTrajectory:
    """ Time histories at the grid nodes from the entry state; the last row is the stop.

        Attributes:
            t_s (list[float | None]):
            altitude_m (list[float | None]):
            longitude_deg (list[float | None]):
            latitude_deg (list[float | None]):
            speed_mps (list[float | None]):
            flight_path_deg (list[float | None]):
            heading_deg (list[float | None]):
            alpha_deg (list[float | None]):
            bank_deg (list[float | None]):
            q_pa (list[float | None]):
            heat_rate_w_m2 (list[float | None]):
            load_g (list[float | None]):
            mach (list[float | None] | Unset):
     """

    t_s: list[float | None]
    altitude_m: list[float | None]
    longitude_deg: list[float | None]
    latitude_deg: list[float | None]
    speed_mps: list[float | None]
    flight_path_deg: list[float | None]
    heading_deg: list[float | None]
    alpha_deg: list[float | None]
    bank_deg: list[float | None]
    q_pa: list[float | None]
    heat_rate_w_m2: list[float | None]
    load_g: list[float | None]
    mach: list[float | None] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        t_s = []
        for componentsschemas_series_item_data in self.t_s:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            t_s.append(componentsschemas_series_item)



        altitude_m = []
        for componentsschemas_series_item_data in self.altitude_m:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            altitude_m.append(componentsschemas_series_item)



        longitude_deg = []
        for componentsschemas_series_item_data in self.longitude_deg:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            longitude_deg.append(componentsschemas_series_item)



        latitude_deg = []
        for componentsschemas_series_item_data in self.latitude_deg:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            latitude_deg.append(componentsschemas_series_item)



        speed_mps = []
        for componentsschemas_series_item_data in self.speed_mps:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            speed_mps.append(componentsschemas_series_item)



        flight_path_deg = []
        for componentsschemas_series_item_data in self.flight_path_deg:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            flight_path_deg.append(componentsschemas_series_item)



        heading_deg = []
        for componentsschemas_series_item_data in self.heading_deg:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            heading_deg.append(componentsschemas_series_item)



        alpha_deg = []
        for componentsschemas_series_item_data in self.alpha_deg:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            alpha_deg.append(componentsschemas_series_item)



        bank_deg = []
        for componentsschemas_series_item_data in self.bank_deg:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            bank_deg.append(componentsschemas_series_item)



        q_pa = []
        for componentsschemas_series_item_data in self.q_pa:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            q_pa.append(componentsschemas_series_item)



        heat_rate_w_m2 = []
        for componentsschemas_series_item_data in self.heat_rate_w_m2:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            heat_rate_w_m2.append(componentsschemas_series_item)



        load_g = []
        for componentsschemas_series_item_data in self.load_g:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            load_g.append(componentsschemas_series_item)



        mach: list[float | None] | Unset = UNSET
        if not isinstance(self.mach, Unset):
            mach = []
            for componentsschemas_series_item_data in self.mach:
                componentsschemas_series_item: float | None
                componentsschemas_series_item = componentsschemas_series_item_data
                mach.append(componentsschemas_series_item)




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "t_s": t_s,
            "altitude_m": altitude_m,
            "longitude_deg": longitude_deg,
            "latitude_deg": latitude_deg,
            "speed_mps": speed_mps,
            "flight_path_deg": flight_path_deg,
            "heading_deg": heading_deg,
            "alpha_deg": alpha_deg,
            "bank_deg": bank_deg,
            "q_pa": q_pa,
            "heat_rate_w_m2": heat_rate_w_m2,
            "load_g": load_g,
        })
        if mach is not UNSET:
            field_dict["mach"] = mach

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        t_s = []
        _t_s = d.pop("t_s")
        for componentsschemas_series_item_data in (_t_s):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            t_s.append(componentsschemas_series_item)


        altitude_m = []
        _altitude_m = d.pop("altitude_m")
        for componentsschemas_series_item_data in (_altitude_m):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            altitude_m.append(componentsschemas_series_item)


        longitude_deg = []
        _longitude_deg = d.pop("longitude_deg")
        for componentsschemas_series_item_data in (_longitude_deg):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            longitude_deg.append(componentsschemas_series_item)


        latitude_deg = []
        _latitude_deg = d.pop("latitude_deg")
        for componentsschemas_series_item_data in (_latitude_deg):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            latitude_deg.append(componentsschemas_series_item)


        speed_mps = []
        _speed_mps = d.pop("speed_mps")
        for componentsschemas_series_item_data in (_speed_mps):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            speed_mps.append(componentsschemas_series_item)


        flight_path_deg = []
        _flight_path_deg = d.pop("flight_path_deg")
        for componentsschemas_series_item_data in (_flight_path_deg):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            flight_path_deg.append(componentsschemas_series_item)


        heading_deg = []
        _heading_deg = d.pop("heading_deg")
        for componentsschemas_series_item_data in (_heading_deg):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            heading_deg.append(componentsschemas_series_item)


        alpha_deg = []
        _alpha_deg = d.pop("alpha_deg")
        for componentsschemas_series_item_data in (_alpha_deg):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            alpha_deg.append(componentsschemas_series_item)


        bank_deg = []
        _bank_deg = d.pop("bank_deg")
        for componentsschemas_series_item_data in (_bank_deg):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            bank_deg.append(componentsschemas_series_item)


        q_pa = []
        _q_pa = d.pop("q_pa")
        for componentsschemas_series_item_data in (_q_pa):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            q_pa.append(componentsschemas_series_item)


        heat_rate_w_m2 = []
        _heat_rate_w_m2 = d.pop("heat_rate_w_m2")
        for componentsschemas_series_item_data in (_heat_rate_w_m2):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            heat_rate_w_m2.append(componentsschemas_series_item)


        load_g = []
        _load_g = d.pop("load_g")
        for componentsschemas_series_item_data in (_load_g):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            load_g.append(componentsschemas_series_item)


        _mach = d.pop("mach", UNSET)
        mach: list[float | None] | Unset = UNSET
        if _mach is not UNSET:
            mach = []
            for componentsschemas_series_item_data in _mach:
                def _parse_componentsschemas_series_item(data: object) -> float | None:
                    if data is None:
                        return data
                    return cast(float | None, data)

                componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

                mach.append(componentsschemas_series_item)


        entry_result_trajectory = cls(
            t_s=t_s,
            altitude_m=altitude_m,
            longitude_deg=longitude_deg,
            latitude_deg=latitude_deg,
            speed_mps=speed_mps,
            flight_path_deg=flight_path_deg,
            heading_deg=heading_deg,
            alpha_deg=alpha_deg,
            bank_deg=bank_deg,
            q_pa=q_pa,
            heat_rate_w_m2=heat_rate_w_m2,
            load_g=load_g,
            mach=mach,
        )


        entry_result_trajectory.additional_properties = d
        return entry_result_trajectory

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
