from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="EntryControl")



@_attrs_define
class EntryControl:
    """ A control's box or fixed value (deg), its rate limit (deg/s) and its first guess.

        Attributes:
            min_deg (float | None | Unset):
            max_deg (float | None | Unset):
            fixed_deg (float | None | Unset):
            rate_max_deg_s (float | None | Unset):
            guess_deg (float | list[list[float]] | None | Unset): One value, or `[t_s, deg]` pairs, linear between them (a
                chained study point gets its predecessor's control grid here).
     """

    min_deg: float | None | Unset = UNSET
    max_deg: float | None | Unset = UNSET
    fixed_deg: float | None | Unset = UNSET
    rate_max_deg_s: float | None | Unset = UNSET
    guess_deg: float | list[list[float]] | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        min_deg: float | None | Unset
        if isinstance(self.min_deg, Unset):
            min_deg = UNSET
        else:
            min_deg = self.min_deg

        max_deg: float | None | Unset
        if isinstance(self.max_deg, Unset):
            max_deg = UNSET
        else:
            max_deg = self.max_deg

        fixed_deg: float | None | Unset
        if isinstance(self.fixed_deg, Unset):
            fixed_deg = UNSET
        else:
            fixed_deg = self.fixed_deg

        rate_max_deg_s: float | None | Unset
        if isinstance(self.rate_max_deg_s, Unset):
            rate_max_deg_s = UNSET
        else:
            rate_max_deg_s = self.rate_max_deg_s

        guess_deg: float | list[list[float]] | None | Unset
        if isinstance(self.guess_deg, Unset):
            guess_deg = UNSET
        elif isinstance(self.guess_deg, list):
            guess_deg = []
            for guess_deg_type_1_item_data in self.guess_deg:
                guess_deg_type_1_item = []
                for guess_deg_type_1_item_item_data in guess_deg_type_1_item_data:
                    guess_deg_type_1_item_item: float
                    guess_deg_type_1_item_item = guess_deg_type_1_item_item_data
                    guess_deg_type_1_item.append(guess_deg_type_1_item_item)


                guess_deg.append(guess_deg_type_1_item)


        else:
            guess_deg = self.guess_deg


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if min_deg is not UNSET:
            field_dict["min_deg"] = min_deg
        if max_deg is not UNSET:
            field_dict["max_deg"] = max_deg
        if fixed_deg is not UNSET:
            field_dict["fixed_deg"] = fixed_deg
        if rate_max_deg_s is not UNSET:
            field_dict["rate_max_deg_s"] = rate_max_deg_s
        if guess_deg is not UNSET:
            field_dict["guess_deg"] = guess_deg

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_min_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        min_deg = _parse_min_deg(d.pop("min_deg", UNSET))


        def _parse_max_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_deg = _parse_max_deg(d.pop("max_deg", UNSET))


        def _parse_fixed_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        fixed_deg = _parse_fixed_deg(d.pop("fixed_deg", UNSET))


        def _parse_rate_max_deg_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rate_max_deg_s = _parse_rate_max_deg_s(d.pop("rate_max_deg_s", UNSET))


        def _parse_guess_deg(data: object) -> float | list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                guess_deg_type_1 = []
                _guess_deg_type_1 = data
                for guess_deg_type_1_item_data in (_guess_deg_type_1):
                    guess_deg_type_1_item = []
                    _guess_deg_type_1_item = guess_deg_type_1_item_data
                    for guess_deg_type_1_item_item_data in (_guess_deg_type_1_item):
                        def _parse_guess_deg_type_1_item_item(data: object) -> float:
                            return cast(float, data)

                        guess_deg_type_1_item_item = _parse_guess_deg_type_1_item_item(guess_deg_type_1_item_item_data)

                        guess_deg_type_1_item.append(guess_deg_type_1_item_item)

                    guess_deg_type_1.append(guess_deg_type_1_item)

                return guess_deg_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | list[list[float]] | None | Unset, data)

        guess_deg = _parse_guess_deg(d.pop("guess_deg", UNSET))


        entry_control = cls(
            min_deg=min_deg,
            max_deg=max_deg,
            fixed_deg=fixed_deg,
            rate_max_deg_s=rate_max_deg_s,
            guess_deg=guess_deg,
        )

        return entry_control

