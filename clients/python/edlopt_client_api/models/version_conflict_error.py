from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast
from typing import Literal, cast

if TYPE_CHECKING:
  from ..models.annotations import Annotations





T = TypeVar("T", bound="VersionConflictError")



@_attrs_define
class VersionConflictError:
    """ 
        Attributes:
            error (Literal['version_conflict']):
            message (str):
            version (int): The current annotation_version.
            current (Annotations):
     """

    error: Literal['version_conflict']
    message: str
    version: int
    current: Annotations
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.annotations import Annotations # noqa: PLC0415
        error = self.error

        message = self.message

        version = self.version

        current = self.current.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "error": error,
            "message": message,
            "version": version,
            "current": current,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.annotations import Annotations # noqa: PLC0415
        d = dict(src_dict)
        error = cast(Literal['version_conflict'] , d.pop("error"))
        if error != 'version_conflict':
            raise ValueError(f"error must match const 'version_conflict', got '{error}'")

        message = d.pop("message")

        version = d.pop("version")

        current = Annotations.from_dict(d.pop("current"))




        version_conflict_error = cls(
            error=error,
            message=message,
            version=version,
            current=current,
        )


        version_conflict_error.additional_properties = d
        return version_conflict_error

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
