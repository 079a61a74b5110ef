from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.progress_event import ProgressEvent





T = TypeVar("T", bound="IterationPage")



@_attrs_define
class IterationPage:
    """ 
        Attributes:
            iterations (list[ProgressEvent]):
            next_after (int | None): `after` of the next page when this page is full, else null.
     """

    iterations: list[ProgressEvent]
    next_after: int | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.progress_event import ProgressEvent # noqa: PLC0415
        iterations = []
        for iterations_item_data in self.iterations:
            iterations_item = iterations_item_data.to_dict()
            iterations.append(iterations_item)



        next_after: int | None
        next_after = self.next_after


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "iterations": iterations,
            "next_after": next_after,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.progress_event import ProgressEvent # noqa: PLC0415
        d = dict(src_dict)
        iterations = []
        _iterations = d.pop("iterations")
        for iterations_item_data in (_iterations):
            iterations_item = ProgressEvent.from_dict(iterations_item_data)



            iterations.append(iterations_item)


        def _parse_next_after(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        next_after = _parse_next_after(d.pop("next_after"))


        iteration_page = cls(
            iterations=iterations,
            next_after=next_after,
        )


        iteration_page.additional_properties = d
        return iteration_page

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
