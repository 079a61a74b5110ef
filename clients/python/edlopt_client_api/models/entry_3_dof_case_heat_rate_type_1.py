from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.entry_3_dof_case_heat_rate_type_1_model import Entry3DofCaseHeatRateType1Model






T = TypeVar("T", bound="Entry3DofCaseHeatRateType1")



@_attrs_define
class Entry3DofCaseHeatRateType1:
    """ 
        Attributes:
            model (Entry3DofCaseHeatRateType1Model):
     """

    model: Entry3DofCaseHeatRateType1Model





    def to_dict(self) -> dict[str, Any]:
        model = self.model.value


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "model": model,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        model = Entry3DofCaseHeatRateType1Model(d.pop("model"))




        entry_3_dof_case_heat_rate_type_1 = cls(
            model=model,
        )

        return entry_3_dof_case_heat_rate_type_1

