from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.history_history_item_action import HistoryHistoryItemAction
from ..models.job_status import JobStatus
from ..types import UNSET, Unset
from typing import cast
import datetime

if TYPE_CHECKING:
  from ..models.history_history_item_detail import HistoryHistoryItemDetail





T = TypeVar("T", bound="HistoryHistoryItem")



@_attrs_define
class HistoryHistoryItem:
    """ 
        Attributes:
            at (datetime.datetime):
            actor (str): A token name, `local`, or `system` for the service itself.
            action (HistoryHistoryItemAction):
            status (JobStatus | Unset):
            event_id (int | Unset): The SSE event id of a status transition.
            detail (HistoryHistoryItemDetail | Unset):
     """

    at: datetime.datetime
    actor: str
    action: HistoryHistoryItemAction
    status: JobStatus | Unset = UNSET
    event_id: int | Unset = UNSET
    detail: HistoryHistoryItemDetail | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.history_history_item_detail import HistoryHistoryItemDetail # noqa: PLC0415
        at = self.at.isoformat()

        actor = self.actor

        action = self.action.value

        status: str | Unset = UNSET
        if not isinstance(self.status, Unset):
            status = self.status.value


        event_id = self.event_id

        detail: dict[str, Any] | Unset = UNSET
        if not isinstance(self.detail, Unset):
            detail = self.detail.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "at": at,
            "actor": actor,
            "action": action,
        })
        if status is not UNSET:
            field_dict["status"] = status
        if event_id is not UNSET:
            field_dict["event_id"] = event_id
        if detail is not UNSET:
            field_dict["detail"] = detail

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.history_history_item_detail import HistoryHistoryItemDetail # noqa: PLC0415
        d = dict(src_dict)
        at = datetime.datetime.fromisoformat(d.pop("at"))




        actor = d.pop("actor")

        action = HistoryHistoryItemAction(d.pop("action"))




        _status = d.pop("status", UNSET)
        status: JobStatus | Unset
        if isinstance(_status,  Unset):
            status = UNSET
        else:
            status = JobStatus(_status)




        event_id = d.pop("event_id", UNSET)

        _detail = d.pop("detail", UNSET)
        detail: HistoryHistoryItemDetail | Unset
        if isinstance(_detail,  Unset):
            detail = UNSET
        else:
            detail = HistoryHistoryItemDetail.from_dict(_detail)




        history_history_item = cls(
            at=at,
            actor=actor,
            action=action,
            status=status,
            event_id=event_id,
            detail=detail,
        )


        history_history_item.additional_properties = d
        return history_history_item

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
