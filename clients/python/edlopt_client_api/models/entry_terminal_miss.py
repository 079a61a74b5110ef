from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.entry_state_field import EntryStateField






T = TypeVar("T", bound="EntryTerminalMiss")



@_attrs_define
class EntryTerminalMiss:
    """ 
        Attributes:
            field (EntryStateField):
            target (float):
            value (float):
            tolerance (float):
            miss_in_tolerances (float): (value - target) / tolerance: at most 1 in size when met
     """

    field: EntryStateField
    target: float
    value: float
    tolerance: float
    miss_in_tolerances: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        field = self.field.value

        target = self.target

        value = self.value

        tolerance = self.tolerance

        miss_in_tolerances = self.miss_in_tolerances


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "field": field,
            "target": target,
            "value": value,
            "tolerance": tolerance,
            "miss_in_tolerances": miss_in_tolerances,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        field = EntryStateField(d.pop("field"))




        target = d.pop("target")

        value = d.pop("value")

        tolerance = d.pop("tolerance")

        miss_in_tolerances = d.pop("miss_in_tolerances")

        entry_terminal_miss = cls(
            field=field,
            target=target,
            value=value,
            tolerance=tolerance,
            miss_in_tolerances=miss_in_tolerances,
        )


        entry_terminal_miss.additional_properties = d
        return entry_terminal_miss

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
