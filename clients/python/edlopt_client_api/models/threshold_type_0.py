from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.threshold_failure import ThresholdFailure





T = TypeVar("T", bound="ThresholdType0")



@_attrs_define
class ThresholdType0:
    """ Threshold studies only; the outcome so far, final once `finished` is true.

        Attributes:
            path (str | Unset):
            largest_succeeded (float | None | Unset):
            largest_succeeded_index (int | None | Unset):
            largest_succeeded_job_id (None | str | Unset):
            first_failed (None | ThresholdFailure | Unset):
            finished (bool | Unset):
            reached_max (bool | Unset):
     """

    path: str | Unset = UNSET
    largest_succeeded: float | None | Unset = UNSET
    largest_succeeded_index: int | None | Unset = UNSET
    largest_succeeded_job_id: None | str | Unset = UNSET
    first_failed: None | ThresholdFailure | Unset = UNSET
    finished: bool | Unset = UNSET
    reached_max: bool | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.threshold_failure import ThresholdFailure # noqa: PLC0415
        path = self.path

        largest_succeeded: float | None | Unset
        if isinstance(self.largest_succeeded, Unset):
            largest_succeeded = UNSET
        else:
            largest_succeeded = self.largest_succeeded

        largest_succeeded_index: int | None | Unset
        if isinstance(self.largest_succeeded_index, Unset):
            largest_succeeded_index = UNSET
        else:
            largest_succeeded_index = self.largest_succeeded_index

        largest_succeeded_job_id: None | str | Unset
        if isinstance(self.largest_succeeded_job_id, Unset):
            largest_succeeded_job_id = UNSET
        else:
            largest_succeeded_job_id = self.largest_succeeded_job_id

        first_failed: dict[str, Any] | None | Unset
        if isinstance(self.first_failed, Unset):
            first_failed = UNSET
        elif isinstance(self.first_failed, ThresholdFailure):
            first_failed = self.first_failed.to_dict()
        else:
            first_failed = self.first_failed

        finished = self.finished

        reached_max = self.reached_max


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
        })
        if path is not UNSET:
            field_dict["path"] = path
        if largest_succeeded is not UNSET:
            field_dict["largest_succeeded"] = largest_succeeded
        if largest_succeeded_index is not UNSET:
            field_dict["largest_succeeded_index"] = largest_succeeded_index
        if largest_succeeded_job_id is not UNSET:
            field_dict["largest_succeeded_job_id"] = largest_succeeded_job_id
        if first_failed is not UNSET:
            field_dict["first_failed"] = first_failed
        if finished is not UNSET:
            field_dict["finished"] = finished
        if reached_max is not UNSET:
            field_dict["reached_max"] = reached_max

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.threshold_failure import ThresholdFailure # noqa: PLC0415
        d = dict(src_dict)
        path = d.pop("path", UNSET)

        def _parse_largest_succeeded(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        largest_succeeded = _parse_largest_succeeded(d.pop("largest_succeeded", UNSET))


        def _parse_largest_succeeded_index(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        largest_succeeded_index = _parse_largest_succeeded_index(d.pop("largest_succeeded_index", UNSET))


        def _parse_largest_succeeded_job_id(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        largest_succeeded_job_id = _parse_largest_succeeded_job_id(d.pop("largest_succeeded_job_id", UNSET))


        def _parse_first_failed(data: object) -> None | ThresholdFailure | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                first_failed_type_0 = ThresholdFailure.from_dict(data)



                return first_failed_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ThresholdFailure | Unset, data)

        first_failed = _parse_first_failed(d.pop("first_failed", UNSET))


        finished = d.pop("finished", UNSET)

        reached_max = d.pop("reached_max", UNSET)

        threshold_type_0 = cls(
            path=path,
            largest_succeeded=largest_succeeded,
            largest_succeeded_index=largest_succeeded_index,
            largest_succeeded_job_id=largest_succeeded_job_id,
            first_failed=first_failed,
            finished=finished,
            reached_max=reached_max,
        )


        threshold_type_0.additional_properties = d
        return threshold_type_0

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
