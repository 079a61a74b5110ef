from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.entry_3_dof_case_aerodynamics_type_1_model import Entry3DofCaseAerodynamicsType1Model






T = TypeVar("T", bound="Entry3DofCaseAerodynamicsType1")



@_attrs_define
class Entry3DofCaseAerodynamicsType1:
    """ 
        Attributes:
            model (Entry3DofCaseAerodynamicsType1Model):
            cone_half_angle_deg (float):
            reference_area_m2 (float):
            mass_kg (float):
     """

    model: Entry3DofCaseAerodynamicsType1Model
    cone_half_angle_deg: float
    reference_area_m2: float
    mass_kg: float





    def to_dict(self) -> dict[str, Any]:
        model = self.model.value

        cone_half_angle_deg = self.cone_half_angle_deg

        reference_area_m2 = self.reference_area_m2

        mass_kg = self.mass_kg


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "model": model,
            "cone_half_angle_deg": cone_half_angle_deg,
            "reference_area_m2": reference_area_m2,
            "mass_kg": mass_kg,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        model = Entry3DofCaseAerodynamicsType1Model(d.pop("model"))




        cone_half_angle_deg = d.pop("cone_half_angle_deg")

        reference_area_m2 = d.pop("reference_area_m2")

        mass_kg = d.pop("mass_kg")

        entry_3_dof_case_aerodynamics_type_1 = cls(
            model=model,
            cone_half_angle_deg=cone_half_angle_deg,
            reference_area_m2=reference_area_m2,
            mass_kg=mass_kg,
        )

        return entry_3_dof_case_aerodynamics_type_1

