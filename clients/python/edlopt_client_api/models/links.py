from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="Links")



@_attrs_define
class Links:
    """ 
        Attributes:
            self_ (str):
            events (str):
            result (str):
            iterations (str):
            cancel (str):
            trajectory (str):
            history (str):
            export (str):
     """

    self_: str
    events: str
    result: str
    iterations: str
    cancel: str
    trajectory: str
    history: str
    export: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        self_ = self.self_

        events = self.events

        result = self.result

        iterations = self.iterations

        cancel = self.cancel

        trajectory = self.trajectory

        history = self.history

        export = self.export


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "self": self_,
            "events": events,
            "result": result,
            "iterations": iterations,
            "cancel": cancel,
            "trajectory": trajectory,
            "history": history,
            "export": export,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        self_ = d.pop("self")

        events = d.pop("events")

        result = d.pop("result")

        iterations = d.pop("iterations")

        cancel = d.pop("cancel")

        trajectory = d.pop("trajectory")

        history = d.pop("history")

        export = d.pop("export")

        links = cls(
            self_=self_,
            events=events,
            result=result,
            iterations=iterations,
            cancel=cancel,
            trajectory=trajectory,
            history=history,
            export=export,
        )


        links.additional_properties = d
        return links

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
