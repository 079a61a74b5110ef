from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.study_status import StudyStatus
from ..models.study_summary_kind import StudySummaryKind
from typing import cast
from uuid import UUID
import datetime

if TYPE_CHECKING:
  from ..models.study_summary_counts import StudySummaryCounts
  from ..models.study_summary_links import StudySummaryLinks
  from ..models.threshold_type_0 import ThresholdType0





T = TypeVar("T", bound="StudySummary")



@_attrs_define
class StudySummary:
    """ 
        Attributes:
            id (UUID):
            name (str):
            owner (str): The submitting token's name (`local` with `--auth off`); the study's child jobs have the same
                owner.
            tags (list[str]):
            note (str): Markdown, at most 64 KiB.
            annotation_version (int):
            kind (StudySummaryKind):
            status (StudyStatus):
            created_at (datetime.datetime):
            finished_at (datetime.datetime | None):
            paths (list[str]):
            total_points (int):
            counts (StudySummaryCounts): Points by status.
            threshold (None | ThresholdType0): Threshold studies only; the outcome so far, final once `finished` is true.
            links (StudySummaryLinks):
     """

    id: UUID
    name: str
    owner: str
    tags: list[str]
    note: str
    annotation_version: int
    kind: StudySummaryKind
    status: StudyStatus
    created_at: datetime.datetime
    finished_at: datetime.datetime | None
    paths: list[str]
    total_points: int
    counts: StudySummaryCounts
    threshold: None | ThresholdType0
    links: StudySummaryLinks
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.study_summary_counts import StudySummaryCounts # noqa: PLC0415
        from ..models.study_summary_links import StudySummaryLinks # noqa: PLC0415
        from ..models.threshold_type_0 import ThresholdType0 # noqa: PLC0415
        id = str(self.id)

        name = self.name

        owner = self.owner

        tags = self.tags



        note = self.note

        annotation_version = self.annotation_version

        kind = self.kind.value

        status = self.status.value

        created_at = self.created_at.isoformat()

        finished_at: None | str
        if isinstance(self.finished_at, datetime.datetime):
            finished_at = self.finished_at.isoformat()
        else:
            finished_at = self.finished_at

        paths = self.paths



        total_points = self.total_points

        counts = self.counts.to_dict()

        threshold: dict[str, Any] | None
        if isinstance(self.threshold, ThresholdType0):
            threshold = self.threshold.to_dict()
        else:
            threshold = self.threshold

        links = self.links.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "id": id,
            "name": name,
            "owner": owner,
            "tags": tags,
            "note": note,
            "annotation_version": annotation_version,
            "kind": kind,
            "status": status,
            "created_at": created_at,
            "finished_at": finished_at,
            "paths": paths,
            "total_points": total_points,
            "counts": counts,
            "threshold": threshold,
            "links": links,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.study_summary_counts import StudySummaryCounts # noqa: PLC0415
        from ..models.study_summary_links import StudySummaryLinks # noqa: PLC0415
        from ..models.threshold_type_0 import ThresholdType0 # noqa: PLC0415
        d = dict(src_dict)
        id = UUID(d.pop("id"))




        name = d.pop("name")

        owner = d.pop("owner")

        tags = cast(list[str], d.pop("tags"))


        note = d.pop("note")

        annotation_version = d.pop("annotation_version")

        kind = StudySummaryKind(d.pop("kind"))




        status = StudyStatus(d.pop("status"))




        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        def _parse_finished_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                finished_at_type_0 = datetime.datetime.fromisoformat(data)



                return finished_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        finished_at = _parse_finished_at(d.pop("finished_at"))


        paths = cast(list[str], d.pop("paths"))


        total_points = d.pop("total_points")

        counts = StudySummaryCounts.from_dict(d.pop("counts"))




        def _parse_threshold(data: object) -> None | ThresholdType0:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_threshold_type_0 = ThresholdType0.from_dict(data)



                return componentsschemas_threshold_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ThresholdType0, data)

        threshold = _parse_threshold(d.pop("threshold"))


        links = StudySummaryLinks.from_dict(d.pop("links"))




        study_summary = cls(
            id=id,
            name=name,
            owner=owner,
            tags=tags,
            note=note,
            annotation_version=annotation_version,
            kind=kind,
            status=status,
            created_at=created_at,
            finished_at=finished_at,
            paths=paths,
            total_points=total_points,
            counts=counts,
            threshold=threshold,
            links=links,
        )


        study_summary.additional_properties = d
        return study_summary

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
