from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.entry_3_dof_case_atmosphere_type_0_model import Entry3DofCaseAtmosphereType0Model






T = TypeVar("T", bound="Entry3DofCaseAtmosphereType0")



@_attrs_define
class Entry3DofCaseAtmosphereType0:
    """ 
        Attributes:
            model (Entry3DofCaseAtmosphereType0Model):
            rho0_kg_m3 (float):
            scale_height_m (float):
     """

    model: Entry3DofCaseAtmosphereType0Model
    rho0_kg_m3: float
    scale_height_m: float





    def to_dict(self) -> dict[str, Any]:
        model = self.model.value

        rho0_kg_m3 = self.rho0_kg_m3

        scale_height_m = self.scale_height_m


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "model": model,
            "rho0_kg_m3": rho0_kg_m3,
            "scale_height_m": scale_height_m,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        model = Entry3DofCaseAtmosphereType0Model(d.pop("model"))




        rho0_kg_m3 = d.pop("rho0_kg_m3")

        scale_height_m = d.pop("scale_height_m")

        entry_3_dof_case_atmosphere_type_0 = cls(
            model=model,
            rho0_kg_m3=rho0_kg_m3,
            scale_height_m=scale_height_m,
        )

        return entry_3_dof_case_atmosphere_type_0

