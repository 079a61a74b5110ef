from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.job_status import JobStatus
from typing import cast

if TYPE_CHECKING:
  from ..models.imported_check import ImportedCheck
  from ..models.links import Links
  from ..models.source import Source





T = TypeVar("T", bound="Imported")



@_attrs_define
class Imported:
    """ 
        Attributes:
            id (str):
            status (JobStatus):
            owner (str):
            source (Source):
            links (Links):
            check (ImportedCheck): The stated and re-flown entry miss (`stated`, `reflown`) and the comparison's tolerances
                (`tolerances`: `design` and `flown`, each `{rel, abs}`). An `entry_3dof` bundle is not re-flown: `stated` is its
                terminal misses, `reflown` null.
     """

    id: str
    status: JobStatus
    owner: str
    source: Source
    links: Links
    check: ImportedCheck
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.imported_check import ImportedCheck # noqa: PLC0415
        from ..models.links import Links # noqa: PLC0415
        from ..models.source import Source # noqa: PLC0415
        id = self.id

        status = self.status.value

        owner = self.owner

        source = self.source.to_dict()

        links = self.links.to_dict()

        check = self.check.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "id": id,
            "status": status,
            "owner": owner,
            "source": source,
            "links": links,
            "check": check,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.imported_check import ImportedCheck # noqa: PLC0415
        from ..models.links import Links # noqa: PLC0415
        from ..models.source import Source # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        status = JobStatus(d.pop("status"))




        owner = d.pop("owner")

        source = Source.from_dict(d.pop("source"))




        links = Links.from_dict(d.pop("links"))




        check = ImportedCheck.from_dict(d.pop("check"))




        imported = cls(
            id=id,
            status=status,
            owner=owner,
            source=source,
            links=links,
            check=check,
        )


        imported.additional_properties = d
        return imported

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
