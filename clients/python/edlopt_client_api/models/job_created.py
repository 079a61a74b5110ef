from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.job_status import JobStatus
from typing import cast
from uuid import UUID

if TYPE_CHECKING:
  from ..models.links import Links





T = TypeVar("T", bound="JobCreated")



@_attrs_define
class JobCreated:
    """ 
        Attributes:
            owner (str): The submitting token's name (`local` with auth off).
            id (UUID):
            status (JobStatus):
            links (Links):
     """

    owner: str
    id: UUID
    status: JobStatus
    links: Links
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.links import Links # noqa: PLC0415
        owner = self.owner

        id = str(self.id)

        status = self.status.value

        links = self.links.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "owner": owner,
            "id": id,
            "status": status,
            "links": links,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.links import Links # noqa: PLC0415
        d = dict(src_dict)
        owner = d.pop("owner")

        id = UUID(d.pop("id"))




        status = JobStatus(d.pop("status"))




        links = Links.from_dict(d.pop("links"))




        job_created = cls(
            owner=owner,
            id=id,
            status=status,
            links=links,
        )


        job_created.additional_properties = d
        return job_created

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
