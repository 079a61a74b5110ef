from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.entry_3_dof_case_heat_rate_type_0_model import Entry3DofCaseHeatRateType0Model
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Entry3DofCaseHeatRateType0")



@_attrs_define
class Entry3DofCaseHeatRateType0:
    """ 
        Attributes:
            model (Entry3DofCaseHeatRateType0Model):
            nose_radius_m (float):
            k (float | None | Unset):
     """

    model: Entry3DofCaseHeatRateType0Model
    nose_radius_m: float
    k: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        model = self.model.value

        nose_radius_m = self.nose_radius_m

        k: float | None | Unset
        if isinstance(self.k, Unset):
            k = UNSET
        else:
            k = self.k


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "model": model,
            "nose_radius_m": nose_radius_m,
        })
        if k is not UNSET:
            field_dict["k"] = k

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        model = Entry3DofCaseHeatRateType0Model(d.pop("model"))




        nose_radius_m = d.pop("nose_radius_m")

        def _parse_k(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        k = _parse_k(d.pop("k", UNSET))


        entry_3_dof_case_heat_rate_type_0 = cls(
            model=model,
            nose_radius_m=nose_radius_m,
            k=k,
        )

        return entry_3_dof_case_heat_rate_type_0

