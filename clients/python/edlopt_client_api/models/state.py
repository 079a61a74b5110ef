from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="State")



@_attrs_define
class State:
    """ 
        Attributes:
            x_m (float):
            y_m (float):
            vx_mps (float):
            vy_mps (float):
     """

    x_m: float
    y_m: float
    vx_mps: float
    vy_mps: float





    def to_dict(self) -> dict[str, Any]:
        x_m = self.x_m

        y_m = self.y_m

        vx_mps = self.vx_mps

        vy_mps = self.vy_mps


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "x_m": x_m,
            "y_m": y_m,
            "vx_mps": vx_mps,
            "vy_mps": vy_mps,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        x_m = d.pop("x_m")

        y_m = d.pop("y_m")

        vx_mps = d.pop("vx_mps")

        vy_mps = d.pop("vy_mps")

        state = cls(
            x_m=x_m,
            y_m=y_m,
            vx_mps=vx_mps,
            vy_mps=vy_mps,
        )

        return state

