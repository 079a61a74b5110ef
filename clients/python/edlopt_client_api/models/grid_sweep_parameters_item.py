from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="GridSweepParametersItem")



@_attrs_define
class GridSweepParametersItem:
    """ 
        Attributes:
            path (str): Dotted path to a numeric field of the case, e.g. `constraints.q_max_pa`, `wind.scale`; of an
                `entry_3dof` case e.g. `terminal.latitude_deg.value`, `constraints.heat_rate_max_w_m2`,
                `initial.flight_path_deg`, `aerodynamics.mass_kg`.
            values (list[float]):
     """

    path: str
    values: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        path = self.path

        values = self.values




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "path": path,
            "values": values,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        path = d.pop("path")

        values = cast(list[float], d.pop("values"))


        grid_sweep_parameters_item = cls(
            path=path,
            values=values,
        )


        grid_sweep_parameters_item.additional_properties = d
        return grid_sweep_parameters_item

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
