from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.entry_3_dof_case_aerodynamics_type_0_model import Entry3DofCaseAerodynamicsType0Model
from typing import cast






T = TypeVar("T", bound="Entry3DofCaseAerodynamicsType0")



@_attrs_define
class Entry3DofCaseAerodynamicsType0:
    """ C_L and C_D polynomials in alpha (deg), lowest order first.

        Attributes:
            model (Entry3DofCaseAerodynamicsType0Model):
            lift_coefficients (list[float]):
            drag_coefficients (list[float]):
            reference_area_m2 (float):
            mass_kg (float):
     """

    model: Entry3DofCaseAerodynamicsType0Model
    lift_coefficients: list[float]
    drag_coefficients: list[float]
    reference_area_m2: float
    mass_kg: float





    def to_dict(self) -> dict[str, Any]:
        model = self.model.value

        lift_coefficients = self.lift_coefficients



        drag_coefficients = self.drag_coefficients



        reference_area_m2 = self.reference_area_m2

        mass_kg = self.mass_kg


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "model": model,
            "lift_coefficients": lift_coefficients,
            "drag_coefficients": drag_coefficients,
            "reference_area_m2": reference_area_m2,
            "mass_kg": mass_kg,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        model = Entry3DofCaseAerodynamicsType0Model(d.pop("model"))




        lift_coefficients = cast(list[float], d.pop("lift_coefficients"))


        drag_coefficients = cast(list[float], d.pop("drag_coefficients"))


        reference_area_m2 = d.pop("reference_area_m2")

        mass_kg = d.pop("mass_kg")

        entry_3_dof_case_aerodynamics_type_0 = cls(
            model=model,
            lift_coefficients=lift_coefficients,
            drag_coefficients=drag_coefficients,
            reference_area_m2=reference_area_m2,
            mass_kg=mass_kg,
        )

        return entry_3_dof_case_aerodynamics_type_0

