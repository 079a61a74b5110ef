from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.entry_3_dof_case_atmosphere_type_1_model import Entry3DofCaseAtmosphereType1Model






T = TypeVar("T", bound="Entry3DofCaseAtmosphereType1")



@_attrs_define
class Entry3DofCaseAtmosphereType1:
    """ 
        Attributes:
            model (Entry3DofCaseAtmosphereType1Model):
     """

    model: Entry3DofCaseAtmosphereType1Model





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
        model = Entry3DofCaseAtmosphereType1Model(d.pop("model"))




        entry_3_dof_case_atmosphere_type_1 = cls(
            model=model,
        )

        return entry_3_dof_case_atmosphere_type_1

