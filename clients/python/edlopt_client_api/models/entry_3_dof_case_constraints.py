from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Entry3DofCaseConstraints")



@_attrs_define
class Entry3DofCaseConstraints:
    """ 
        Attributes:
            q_max_pa (float | None | Unset):
            heat_rate_max_w_m2 (float | None | Unset):
            load_max_g (float | None | Unset):
     """

    q_max_pa: float | None | Unset = UNSET
    heat_rate_max_w_m2: float | None | Unset = UNSET
    load_max_g: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        q_max_pa: float | None | Unset
        if isinstance(self.q_max_pa, Unset):
            q_max_pa = UNSET
        else:
            q_max_pa = self.q_max_pa

        heat_rate_max_w_m2: float | None | Unset
        if isinstance(self.heat_rate_max_w_m2, Unset):
            heat_rate_max_w_m2 = UNSET
        else:
            heat_rate_max_w_m2 = self.heat_rate_max_w_m2

        load_max_g: float | None | Unset
        if isinstance(self.load_max_g, Unset):
            load_max_g = UNSET
        else:
            load_max_g = self.load_max_g


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if q_max_pa is not UNSET:
            field_dict["q_max_pa"] = q_max_pa
        if heat_rate_max_w_m2 is not UNSET:
            field_dict["heat_rate_max_w_m2"] = heat_rate_max_w_m2
        if load_max_g is not UNSET:
            field_dict["load_max_g"] = load_max_g

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_q_max_pa(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        q_max_pa = _parse_q_max_pa(d.pop("q_max_pa", UNSET))


        def _parse_heat_rate_max_w_m2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        heat_rate_max_w_m2 = _parse_heat_rate_max_w_m2(d.pop("heat_rate_max_w_m2", UNSET))


        def _parse_load_max_g(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        load_max_g = _parse_load_max_g(d.pop("load_max_g", UNSET))


        entry_3_dof_case_constraints = cls(
            q_max_pa=q_max_pa,
            heat_rate_max_w_m2=heat_rate_max_w_m2,
            load_max_g=load_max_g,
        )

        return entry_3_dof_case_constraints

