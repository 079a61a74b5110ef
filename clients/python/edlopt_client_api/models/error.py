from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset






T = TypeVar("T", bound="Error")



@_attrs_define
class Error:
    """ 
        Attributes:
            error (str): Machine-readable code: not_found, invalid_query, invalid_header, invalid_host,
                unsupported_media_type, payload_too_large, queue_full, owner_queue_full, internal, ...
            message (str):
            field (str | Unset):
            limit_bytes (int | Unset):
            retry_after_s (int | Unset):
     """

    error: str
    message: str
    field: str | Unset = UNSET
    limit_bytes: int | Unset = UNSET
    retry_after_s: int | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        error = self.error

        message = self.message

        field = self.field

        limit_bytes = self.limit_bytes

        retry_after_s = self.retry_after_s


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "error": error,
            "message": message,
        })
        if field is not UNSET:
            field_dict["field"] = field
        if limit_bytes is not UNSET:
            field_dict["limit_bytes"] = limit_bytes
        if retry_after_s is not UNSET:
            field_dict["retry_after_s"] = retry_after_s

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        error = d.pop("error")

        message = d.pop("message")

        field = d.pop("field", UNSET)

        limit_bytes = d.pop("limit_bytes", UNSET)

        retry_after_s = d.pop("retry_after_s", UNSET)

        error = cls(
            error=error,
            message=message,
            field=field,
            limit_bytes=limit_bytes,
            retry_after_s=retry_after_s,
        )


        error.additional_properties = d
        return error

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
