from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import Literal, cast






T = TypeVar("T", bound="GetJobIterationsResponse503")



@_attrs_define
class GetJobIterationsResponse503:
    """ 
        Attributes:
            error (Literal['storage_unavailable']):
            cause (str):
            message (str):
     """

    error: Literal['storage_unavailable']
    cause: str
    message: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        error = self.error

        cause = self.cause

        message = self.message


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "error": error,
            "cause": cause,
            "message": message,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        error = cast(Literal['storage_unavailable'] , d.pop("error"))
        if error != 'storage_unavailable':
            raise ValueError(f"error must match const 'storage_unavailable', got '{error}'")

        cause = d.pop("cause")

        message = d.pop("message")

        get_job_iterations_response_503 = cls(
            error=error,
            cause=cause,
            message=message,
        )


        get_job_iterations_response_503.additional_properties = d
        return get_job_iterations_response_503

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
