from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.study_status import StudyStatus
from typing import cast

if TYPE_CHECKING:
  from ..models.study_point import StudyPoint
  from ..models.threshold_type_0 import ThresholdType0





T = TypeVar("T", bound="StudyResults")



@_attrs_define
class StudyResults:
    """ 
        Attributes:
            id (str):
            status (StudyStatus):
            paths (list[str]):
            points (list[StudyPoint]):
            threshold (None | ThresholdType0): Threshold studies only; the outcome so far, final once `finished` is true.
     """

    id: str
    status: StudyStatus
    paths: list[str]
    points: list[StudyPoint]
    threshold: None | ThresholdType0
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.study_point import StudyPoint # noqa: PLC0415
        from ..models.threshold_type_0 import ThresholdType0 # noqa: PLC0415
        id = self.id

        status = self.status.value

        paths = self.paths



        points = []
        for points_item_data in self.points:
            points_item = points_item_data.to_dict()
            points.append(points_item)



        threshold: dict[str, Any] | None
        if isinstance(self.threshold, ThresholdType0):
            threshold = self.threshold.to_dict()
        else:
            threshold = self.threshold


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "id": id,
            "status": status,
            "paths": paths,
            "points": points,
            "threshold": threshold,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.study_point import StudyPoint # noqa: PLC0415
        from ..models.threshold_type_0 import ThresholdType0 # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        status = StudyStatus(d.pop("status"))




        paths = cast(list[str], d.pop("paths"))


        points = []
        _points = d.pop("points")
        for points_item_data in (_points):
            points_item = StudyPoint.from_dict(points_item_data)



            points.append(points_item)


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


        study_results = cls(
            id=id,
            status=status,
            paths=paths,
            points=points,
            threshold=threshold,
        )


        study_results.additional_properties = d
        return study_results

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
