from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.invalid_case_error_error import InvalidCaseErrorError
from ..types import UNSET, Unset






T = TypeVar("T", bound="InvalidCaseError")



@_attrs_define
class InvalidCaseError:
    """ `invalid_case` (with `rule`), or `idempotency_key_reused` (field `Idempotency-Key`, with the `job_id` the key
    belongs to).

        Attributes:
            error (InvalidCaseErrorError):
            field (str): Dotted path of the offending field, e.g. `design.cone_half_angle_deg`, or `(case)` (malformed JSON,
                data after the case).
            message (str):
            rule (str | Unset):
            job_id (str | Unset):
     """

    error: InvalidCaseErrorError
    field: str
    message: str
    rule: str | Unset = UNSET
    job_id: str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        error = self.error.value

        field = self.field

        message = self.message

        rule = self.rule

        job_id = self.job_id


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "error": error,
            "field": field,
            "message": message,
        })
        if rule is not UNSET:
            field_dict["rule"] = rule
        if job_id is not UNSET:
            field_dict["job_id"] = job_id

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        error = InvalidCaseErrorError(d.pop("error"))




        field = d.pop("field")

        message = d.pop("message")

        rule = d.pop("rule", UNSET)

        job_id = d.pop("job_id", UNSET)

        invalid_case_error = cls(
            error=error,
            field=field,
            message=message,
            rule=rule,
            job_id=job_id,
        )


        invalid_case_error.additional_properties = d
        return invalid_case_error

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
