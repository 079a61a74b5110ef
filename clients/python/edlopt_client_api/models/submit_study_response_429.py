from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.submit_study_response_429_error import SubmitStudyResponse429Error
from ..types import UNSET, Unset






T = TypeVar("T", bound="SubmitStudyResponse429")



@_attrs_define
class SubmitStudyResponse429:
    """ 
        Attributes:
            error (SubmitStudyResponse429Error):
            message (str):
            retry_after_s (int):
            queued (int): Jobs queued under the bound that refused (all, or the owner's).
            max_ (int): That bound.
            asked (int): Jobs the refused work would have queued (1 for a job; a study's points).
            owner (str | Unset): With `owner_queue_full`, the owner whose share is full.
     """

    error: SubmitStudyResponse429Error
    message: str
    retry_after_s: int
    queued: int
    max_: int
    asked: int
    owner: str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        error = self.error.value

        message = self.message

        retry_after_s = self.retry_after_s

        queued = self.queued

        max_ = self.max_

        asked = self.asked

        owner = self.owner


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "error": error,
            "message": message,
            "retry_after_s": retry_after_s,
            "queued": queued,
            "max": max_,
            "asked": asked,
        })
        if owner is not UNSET:
            field_dict["owner"] = owner

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        error = SubmitStudyResponse429Error(d.pop("error"))




        message = d.pop("message")

        retry_after_s = d.pop("retry_after_s")

        queued = d.pop("queued")

        max_ = d.pop("max")

        asked = d.pop("asked")

        owner = d.pop("owner", UNSET)

        submit_study_response_429 = cls(
            error=error,
            message=message,
            retry_after_s=retry_after_s,
            queued=queued,
            max_=max_,
            asked=asked,
            owner=owner,
        )


        submit_study_response_429.additional_properties = d
        return submit_study_response_429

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
