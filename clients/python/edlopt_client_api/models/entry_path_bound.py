from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.entry_path_bound_field import EntryPathBoundField






T = TypeVar("T", bound="EntryPathBound")



@_attrs_define
class EntryPathBound:
    """ 
        Attributes:
            field (EntryPathBoundField):
            max_ (float):
            peak (float):
            excess (float): the peak's excess as a share of the bound (<= 0: inside it)
     """

    field: EntryPathBoundField
    max_: float
    peak: float
    excess: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        field = self.field.value

        max_ = self.max_

        peak = self.peak

        excess = self.excess


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "field": field,
            "max": max_,
            "peak": peak,
            "excess": excess,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        field = EntryPathBoundField(d.pop("field"))




        max_ = d.pop("max")

        peak = d.pop("peak")

        excess = d.pop("excess")

        entry_path_bound = cls(
            field=field,
            max_=max_,
            peak=peak,
            excess=excess,
        )


        entry_path_bound.additional_properties = d
        return entry_path_bound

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
