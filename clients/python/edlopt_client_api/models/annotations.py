from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Annotations")



@_attrs_define
class Annotations:
    """ 
        Attributes:
            owner (str):
            tags (list[str]):
            note (str):
            annotation_version (int):
            id (str | Unset):
     """

    owner: str
    tags: list[str]
    note: str
    annotation_version: int
    id: str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        owner = self.owner

        tags = self.tags



        note = self.note

        annotation_version = self.annotation_version

        id = self.id


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "owner": owner,
            "tags": tags,
            "note": note,
            "annotation_version": annotation_version,
        })
        if id is not UNSET:
            field_dict["id"] = id

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        owner = d.pop("owner")

        tags = cast(list[str], d.pop("tags"))


        note = d.pop("note")

        annotation_version = d.pop("annotation_version")

        id = d.pop("id", UNSET)

        annotations = cls(
            owner=owner,
            tags=tags,
            note=note,
            annotation_version=annotation_version,
            id=id,
        )


        annotations.additional_properties = d
        return annotations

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
