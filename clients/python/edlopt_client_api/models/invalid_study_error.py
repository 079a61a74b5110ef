from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import Literal, cast






T = TypeVar("T", bound="InvalidStudyError")



@_attrs_define
class InvalidStudyError:
    """ 
        Attributes:
            error (Literal['invalid_study']):
            field (str): e.g. `sweep.parameters[0].path`, `sweep.parameters[1].values[3]`,
                `base_case.design.cone_half_angle_deg`, `sweep.step`.
            rule (str):
            message (str):
     """

    error: Literal['invalid_study']
    field: str
    rule: str
    message: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        error = self.error

        field = self.field

        rule = self.rule

        message = self.message


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "error": error,
            "field": field,
            "rule": rule,
            "message": message,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        error = cast(Literal['invalid_study'] , d.pop("error"))
        if error != 'invalid_study':
            raise ValueError(f"error must match const 'invalid_study', got '{error}'")

        field = d.pop("field")

        rule = d.pop("rule")

        message = d.pop("message")

        invalid_study_error = cls(
            error=error,
            field=field,
            rule=rule,
            message=message,
        )


        invalid_study_error.additional_properties = d
        return invalid_study_error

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
