from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="EntryResultControlGrid")



@_attrs_define
class EntryResultControlGrid:
    """ 
        Attributes:
            node_interval_s (float):
            alpha_deg (list[float | None]):
            bank_deg (list[float | None]):
     """

    node_interval_s: float
    alpha_deg: list[float | None]
    bank_deg: list[float | None]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        node_interval_s = self.node_interval_s

        alpha_deg = []
        for componentsschemas_series_item_data in self.alpha_deg:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            alpha_deg.append(componentsschemas_series_item)



        bank_deg = []
        for componentsschemas_series_item_data in self.bank_deg:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            bank_deg.append(componentsschemas_series_item)




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "node_interval_s": node_interval_s,
            "alpha_deg": alpha_deg,
            "bank_deg": bank_deg,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        node_interval_s = d.pop("node_interval_s")

        alpha_deg = []
        _alpha_deg = d.pop("alpha_deg")
        for componentsschemas_series_item_data in (_alpha_deg):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            alpha_deg.append(componentsschemas_series_item)


        bank_deg = []
        _bank_deg = d.pop("bank_deg")
        for componentsschemas_series_item_data in (_bank_deg):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            bank_deg.append(componentsschemas_series_item)


        entry_result_control_grid = cls(
            node_interval_s=node_interval_s,
            alpha_deg=alpha_deg,
            bank_deg=bank_deg,
        )


        entry_result_control_grid.additional_properties = d
        return entry_result_control_grid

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
