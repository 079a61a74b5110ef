from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="CaseWarmStart")



@_attrs_define
class CaseWarmStart:
    """ Start from that finished job's design and angle-of-attack history (wind-independent; the built-in guess with that
    design if it leaves the model). 422 on `warm_start.job_id` if the job does not exist, has no result, is still queued
    or running, ended `out_of_model` or `failed`, or ended before its first iteration without a pre-solve (its result is
    the initial guess).

        Attributes:
            job_id (str):
     """

    job_id: str





    def to_dict(self) -> dict[str, Any]:
        job_id = self.job_id


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "job_id": job_id,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        job_id = d.pop("job_id")

        case_warm_start = cls(
            job_id=job_id,
        )

        return case_warm_start

