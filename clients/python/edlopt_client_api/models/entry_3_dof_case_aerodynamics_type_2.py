from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.entry_3_dof_case_aerodynamics_type_2_model import Entry3DofCaseAerodynamicsType2Model






T = TypeVar("T", bound="Entry3DofCaseAerodynamicsType2")



@_attrs_define
class Entry3DofCaseAerodynamicsType2:
    """ A capsule at trim, steered by bank alone.

        Attributes:
            model (Entry3DofCaseAerodynamicsType2Model):
            lift_to_drag (float):
            ballistic_coefficient_kg_m2 (float):
     """

    model: Entry3DofCaseAerodynamicsType2Model
    lift_to_drag: float
    ballistic_coefficient_kg_m2: float





    def to_dict(self) -> dict[str, Any]:
        model = self.model.value

        lift_to_drag = self.lift_to_drag

        ballistic_coefficient_kg_m2 = self.ballistic_coefficient_kg_m2


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "model": model,
            "lift_to_drag": lift_to_drag,
            "ballistic_coefficient_kg_m2": ballistic_coefficient_kg_m2,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        model = Entry3DofCaseAerodynamicsType2Model(d.pop("model"))




        lift_to_drag = d.pop("lift_to_drag")

        ballistic_coefficient_kg_m2 = d.pop("ballistic_coefficient_kg_m2")

        entry_3_dof_case_aerodynamics_type_2 = cls(
            model=model,
            lift_to_drag=lift_to_drag,
            ballistic_coefficient_kg_m2=ballistic_coefficient_kg_m2,
        )

        return entry_3_dof_case_aerodynamics_type_2

