from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="CaseControl")



@_attrs_define
class CaseControl:
    """ At least one of the schedules; throttle and thrust_direction_deg only on a glide_parachute_powered case.

        Attributes:
            alpha_deg (list[list[float]] | Unset):
            throttle (list[list[float]] | Unset):
            thrust_direction_deg (list[list[float]] | Unset):
     """

    alpha_deg: list[list[float]] | Unset = UNSET
    throttle: list[list[float]] | Unset = UNSET
    thrust_direction_deg: list[list[float]] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        alpha_deg: list[list[float]] | Unset = UNSET
        if not isinstance(self.alpha_deg, Unset):
            alpha_deg = []
            for alpha_deg_item_data in self.alpha_deg:
                alpha_deg_item = []
                for alpha_deg_item_item_data in alpha_deg_item_data:
                    alpha_deg_item_item: float
                    alpha_deg_item_item = alpha_deg_item_item_data
                    alpha_deg_item.append(alpha_deg_item_item)


                alpha_deg.append(alpha_deg_item)



        throttle: list[list[float]] | Unset = UNSET
        if not isinstance(self.throttle, Unset):
            throttle = []
            for throttle_item_data in self.throttle:
                throttle_item = []
                for throttle_item_item_data in throttle_item_data:
                    throttle_item_item: float
                    throttle_item_item = throttle_item_item_data
                    throttle_item.append(throttle_item_item)


                throttle.append(throttle_item)



        thrust_direction_deg: list[list[float]] | Unset = UNSET
        if not isinstance(self.thrust_direction_deg, Unset):
            thrust_direction_deg = []
            for thrust_direction_deg_item_data in self.thrust_direction_deg:
                thrust_direction_deg_item = []
                for thrust_direction_deg_item_item_data in thrust_direction_deg_item_data:
                    thrust_direction_deg_item_item: float
                    thrust_direction_deg_item_item = thrust_direction_deg_item_item_data
                    thrust_direction_deg_item.append(thrust_direction_deg_item_item)


                thrust_direction_deg.append(thrust_direction_deg_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if alpha_deg is not UNSET:
            field_dict["alpha_deg"] = alpha_deg
        if throttle is not UNSET:
            field_dict["throttle"] = throttle
        if thrust_direction_deg is not UNSET:
            field_dict["thrust_direction_deg"] = thrust_direction_deg

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        _alpha_deg = d.pop("alpha_deg", UNSET)
        alpha_deg: list[list[float]] | Unset = UNSET
        if _alpha_deg is not UNSET:
            alpha_deg = []
            for alpha_deg_item_data in _alpha_deg:
                alpha_deg_item = []
                _alpha_deg_item = alpha_deg_item_data
                for alpha_deg_item_item_data in (_alpha_deg_item):
                    def _parse_alpha_deg_item_item(data: object) -> float:
                        return cast(float, data)

                    alpha_deg_item_item = _parse_alpha_deg_item_item(alpha_deg_item_item_data)

                    alpha_deg_item.append(alpha_deg_item_item)

                alpha_deg.append(alpha_deg_item)


        _throttle = d.pop("throttle", UNSET)
        throttle: list[list[float]] | Unset = UNSET
        if _throttle is not UNSET:
            throttle = []
            for throttle_item_data in _throttle:
                throttle_item = []
                _throttle_item = throttle_item_data
                for throttle_item_item_data in (_throttle_item):
                    def _parse_throttle_item_item(data: object) -> float:
                        return cast(float, data)

                    throttle_item_item = _parse_throttle_item_item(throttle_item_item_data)

                    throttle_item.append(throttle_item_item)

                throttle.append(throttle_item)


        _thrust_direction_deg = d.pop("thrust_direction_deg", UNSET)
        thrust_direction_deg: list[list[float]] | Unset = UNSET
        if _thrust_direction_deg is not UNSET:
            thrust_direction_deg = []
            for thrust_direction_deg_item_data in _thrust_direction_deg:
                thrust_direction_deg_item = []
                _thrust_direction_deg_item = thrust_direction_deg_item_data
                for thrust_direction_deg_item_item_data in (_thrust_direction_deg_item):
                    def _parse_thrust_direction_deg_item_item(data: object) -> float:
                        return cast(float, data)

                    thrust_direction_deg_item_item = _parse_thrust_direction_deg_item_item(thrust_direction_deg_item_item_data)

                    thrust_direction_deg_item.append(thrust_direction_deg_item_item)

                thrust_direction_deg.append(thrust_direction_deg_item)


        case_control = cls(
            alpha_deg=alpha_deg,
            throttle=throttle,
            thrust_direction_deg=thrust_direction_deg,
        )

        return case_control

