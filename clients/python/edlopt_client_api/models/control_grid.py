from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="ControlGrid")



@_attrs_define
class ControlGrid:
    """ The control flown on the integration grid (s_n = n step_s before landing); with the design, all a re-flight needs.
    Absent when the first guess left the model, and in results stored before it existed.

        Attributes:
            step_s (float):
            alpha_rad (list[float | None]): the glide's angle of attack at each grid node (rad); nodes it does not reach
                hold the nearest glide node's value
            throttle (list[float | None] | Unset): powered problem only, in [0, 1]
            thrust_direction_rad (list[float | None] | Unset): powered problem only, from the local horizontal (rad)
     """

    step_s: float
    alpha_rad: list[float | None]
    throttle: list[float | None] | Unset = UNSET
    thrust_direction_rad: list[float | None] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        step_s = self.step_s

        alpha_rad = []
        for alpha_rad_item_data in self.alpha_rad:
            alpha_rad_item: float | None
            alpha_rad_item = alpha_rad_item_data
            alpha_rad.append(alpha_rad_item)



        throttle: list[float | None] | Unset = UNSET
        if not isinstance(self.throttle, Unset):
            throttle = []
            for throttle_item_data in self.throttle:
                throttle_item: float | None
                throttle_item = throttle_item_data
                throttle.append(throttle_item)



        thrust_direction_rad: list[float | None] | Unset = UNSET
        if not isinstance(self.thrust_direction_rad, Unset):
            thrust_direction_rad = []
            for thrust_direction_rad_item_data in self.thrust_direction_rad:
                thrust_direction_rad_item: float | None
                thrust_direction_rad_item = thrust_direction_rad_item_data
                thrust_direction_rad.append(thrust_direction_rad_item)




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "step_s": step_s,
            "alpha_rad": alpha_rad,
        })
        if throttle is not UNSET:
            field_dict["throttle"] = throttle
        if thrust_direction_rad is not UNSET:
            field_dict["thrust_direction_rad"] = thrust_direction_rad

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        step_s = d.pop("step_s")

        alpha_rad = []
        _alpha_rad = d.pop("alpha_rad")
        for alpha_rad_item_data in (_alpha_rad):
            def _parse_alpha_rad_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            alpha_rad_item = _parse_alpha_rad_item(alpha_rad_item_data)

            alpha_rad.append(alpha_rad_item)


        _throttle = d.pop("throttle", UNSET)
        throttle: list[float | None] | Unset = UNSET
        if _throttle is not UNSET:
            throttle = []
            for throttle_item_data in _throttle:
                def _parse_throttle_item(data: object) -> float | None:
                    if data is None:
                        return data
                    return cast(float | None, data)

                throttle_item = _parse_throttle_item(throttle_item_data)

                throttle.append(throttle_item)


        _thrust_direction_rad = d.pop("thrust_direction_rad", UNSET)
        thrust_direction_rad: list[float | None] | Unset = UNSET
        if _thrust_direction_rad is not UNSET:
            thrust_direction_rad = []
            for thrust_direction_rad_item_data in _thrust_direction_rad:
                def _parse_thrust_direction_rad_item(data: object) -> float | None:
                    if data is None:
                        return data
                    return cast(float | None, data)

                thrust_direction_rad_item = _parse_thrust_direction_rad_item(thrust_direction_rad_item_data)

                thrust_direction_rad.append(thrust_direction_rad_item)


        control_grid = cls(
            step_s=step_s,
            alpha_rad=alpha_rad,
            throttle=throttle,
            thrust_direction_rad=thrust_direction_rad,
        )


        control_grid.additional_properties = d
        return control_grid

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
