//! The convergence figure of one job: cost (and mass, where the penalty
//! makes them differ) per iteration above, |ψ| and Γ per iteration below on
//! a log scale.

use anyhow::Result;
use plotters::prelude::*;

use super::draw::{
    AXIS_COLOR, CONV_SIZE, DESC_PX, FONT, GRID_COLOR, LABEL_PX, LegendItem, Sample, color, err,
    extent, legend_strip, line_style, log_range, message_svg_sized, padded, styled_chart,
    styled_log_chart, tick_format,
};
use crate::result::ProgressEvent;

/// The convergence figure: cost per iteration (top, linear) and |psi| and
/// Gamma per iteration (bottom, log scale).
pub fn convergence_svg(events: &[ProgressEvent]) -> Result<String> {
    if events.is_empty() {
        return Ok(message_svg_sized(
            "waiting for the first iteration…",
            CONV_SIZE,
        ));
    }
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, CONV_SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let cost_color = color(0);
        let mass_color = color(7);
        let psi_color = color(1);
        let gamma_color = color(2);
        let show_mass = events.iter().any(|e| (e.cost - e.mass_kg).abs() > 1e-9);
        let mut legend = vec![LegendItem::new("cost J (kg)", cost_color, Sample::Line)];
        if show_mass {
            legend.push(LegendItem::new("mass (kg)", mass_color, Sample::Dashed));
        }
        legend.push(LegendItem::new(
            "|ψ| constraint error",
            psi_color,
            Sample::Line,
        ));
        legend.push(LegendItem::new(
            "Γ projected gradient",
            gamma_color,
            Sample::Line,
        ));
        let body = legend_strip(&root, &legend)?;
        let (_, h) = body.dim_in_pixel();
        let (top, bottom) = body.split_vertically(h / 2 - 14);

        let iters: Vec<f64> = events.iter().map(|e| e.iteration as f64).collect();
        let (i_lo, i_hi) = extent(&iters);
        let (x0, x1) = (i_lo.min(0.0), i_hi.max(i_lo + 1.0));

        // Cost (kg): log scale when it spans more than a factor of 2
        // (early penalties dwarf the converged mass), linear otherwise.
        let (mut c_lo, mut c_hi) = extent(events.iter().map(|e| &e.cost));
        if show_mass {
            let (m_lo, m_hi) = extent(events.iter().map(|e| &e.mass_kg));
            c_lo = c_lo.min(m_lo);
            c_hi = c_hi.max(m_hi);
        }
        let cost_pts: Vec<(f64, f64)> = events
            .iter()
            .filter(|e| e.cost.is_finite())
            .map(|e| (e.iteration as f64, e.cost))
            .collect();
        let mass_pts: Vec<(f64, f64)> = events
            .iter()
            .filter(|e| e.mass_kg.is_finite())
            .map(|e| (e.iteration as f64, e.mass_kg))
            .collect();
        let xf = tick_format(x0, x1);
        macro_rules! cost_panel {
            ($chart:expr) => {{
                let mut chart = $chart;
                chart
                    .draw_series(LineSeries::new(cost_pts.clone(), line_style(cost_color, 2)))
                    .map_err(err)?;
                if show_mass {
                    chart
                        .draw_series(DashedLineSeries::new(
                            mass_pts.clone(),
                            6,
                            4,
                            line_style(mass_color, 1),
                        ))
                        .map_err(err)?;
                }
            }};
        }
        if c_lo > 0.0 && c_hi / c_lo > 2.0 {
            let (y0, y1) = (c_lo * 0.9, c_hi * 1.1);
            let mut chart = ChartBuilder::on(&top)
                .margin_top(8)
                .margin_right(22)
                .margin_left(8)
                .x_label_area_size(26)
                .y_label_area_size(70)
                .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
                .map_err(err)?;
            chart
                .configure_mesh()
                .light_line_style(TRANSPARENT)
                .bold_line_style(GRID_COLOR)
                .axis_style(AXIS_COLOR)
                .label_style((FONT, LABEL_PX).into_font().color(&AXIS_COLOR))
                .axis_desc_style((FONT, DESC_PX).into_font())
                .x_label_formatter(&xf)
                .y_label_formatter(&|v: &f64| format!("{v:.0}"))
                .y_desc("cost J (kg)   [log]")
                .draw()
                .map_err(err)?;
            cost_panel!(chart);
        } else {
            let (y0, y1) = padded(c_lo, c_hi, 0.06);
            cost_panel!(styled_chart(&top, (x0, x1), (y0, y1), None, "cost J (kg)")?);
        }

        // |psi| and Gamma, log scale.
        let positive = |v: f64| v.is_finite() && v > 0.0;
        let (l0, l1) = log_range(
            events.iter().flat_map(|e| [e.psi_norm, e.gamma]),
            (1e-3, 1.0),
        );
        let mut chart = styled_log_chart(
            &bottom,
            (x0, x1),
            (l0, l1),
            "iteration",
            "|ψ| (scaled), Γ   [log scale]",
        )?;
        for (c, get) in [
            (
                psi_color,
                (|e: &ProgressEvent| e.psi_norm) as fn(&ProgressEvent) -> f64,
            ),
            (gamma_color, |e: &ProgressEvent| e.gamma),
        ] {
            chart
                .draw_series(LineSeries::new(
                    events
                        .iter()
                        .filter(|e| positive(get(e)))
                        .map(|e| (e.iteration as f64, get(e))),
                    line_style(c, 2),
                ))
                .map_err(err)?;
        }
        root.present().map_err(err)?;
    }
    Ok(buf)
}
