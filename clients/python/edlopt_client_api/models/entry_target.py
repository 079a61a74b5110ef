from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="EntryTarget")



@_attrs_define
class EntryTarget:
    """ 
        Attributes:
            value (float):
            tolerance (float | None | Unset): met within this (the field's unit); a default per field
     """

    value: float
    tolerance: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        value = self.value

        tolerance: float | None | Unset
        if isinstance(self.tolerance, Unset):
            tolerance = UNSET
        else:
            tolerance = self.tolerance


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "value": value,
        })
        if tolerance is not UNSET:
            field_dict["tolerance"] = tolerance

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        value = d.pop("value")

        def _parse_tolerance(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tolerance = _parse_tolerance(d.pop("tolerance", UNSET))


        entry_target = cls(
            value=value,
            tolerance=tolerance,
        )

        return entry_target

