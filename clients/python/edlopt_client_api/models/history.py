from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.history_history_item import HistoryHistoryItem





T = TypeVar("T", bound="History")



@_attrs_define
class History:
    """ 
        Attributes:
            id (str):
            owner (str):
            history (list[HistoryHistoryItem]):
            deleted (bool | Unset): Present (true) when the resource is deleted (an admin's read).
     """

    id: str
    owner: str
    history: list[HistoryHistoryItem]
    deleted: bool | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.history_history_item import HistoryHistoryItem # noqa: PLC0415
        id = self.id

        owner = self.owner

        history = []
        for history_item_data in self.history:
            history_item = history_item_data.to_dict()
            history.append(history_item)



        deleted = self.deleted


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "id": id,
            "owner": owner,
            "history": history,
        })
        if deleted is not UNSET:
            field_dict["deleted"] = deleted

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.history_history_item import HistoryHistoryItem # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        owner = d.pop("owner")

        history = []
        _history = d.pop("history")
        for history_item_data in (_history):
            history_item = HistoryHistoryItem.from_dict(history_item_data)



            history.append(history_item)


        deleted = d.pop("deleted", UNSET)

        history = cls(
            id=id,
            owner=owner,
            history=history,
            deleted=deleted,
        )


        history.additional_properties = d
        return history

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
