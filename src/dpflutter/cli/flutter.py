"""``dpflutter flutter``: V-g / V-f sweep, tracked modes and critical speeds."""

from __future__ import annotations

import click

from dpflutter.cli.options import (
    wrote, echo_json, case_option, json_option, last_column, load, model_argument, netcdf_option, output_option,
    plot_option, write_netcdf,
)


@click.command("flutter")
@model_argument
@case_option
@json_option
@plot_option
@output_option("--csv", "csv_file", "Write the tracked curves (speed, frequency, damping per mode) to FILE.")
@netcdf_option
def command(model_file: str, case: str, as_json: bool, plot_dir: str | None, csv_file: str | None,
            netcdf_file: str | None) -> None:
    """Flutter and divergence speeds over the model's airspeed range."""
    from dpflutter.analysis import analyze

    from dpflutter.studies.progress import DelayedBar

    model = load(model_file)
    with DelayedBar(f"{model.name}: V-g sweep") as bar:
        result = analyze(model, case, progress=bar)
    for warning in result.warnings:
        click.echo(f"warning: {warning}", err=True)
    if plot_dir:
        from dpflutter.plot.vg import write_vg

        for path in write_vg(result, plot_dir):
            wrote(path)
    if csv_file:
        from dpflutter.io.tables import flutter_csv

        wrote(flutter_csv(result, csv_file))
    if netcdf_file:
        write_netcdf(result, netcdf_file)
    if as_json:
        echo_json(result.summary())
        return
    print_table(result)


def print_table(result) -> None:
    s = result.summary()
    lo, hi = s["speed_range"]
    click.echo(result.name)
    click.echo(f"case {result.case}, rho = {result.density:.4f} kg/m^3, V = {lo:g}-{hi:g} m/s")
    aero = result.aerodynamics
    if aero is not None:
        click.echo(f"aerodynamics: {aero['model']} theory, {aero['compressibility']}")
        lattice = aero.get("lattice")
        if lattice is not None:
            poles = ", ".join(f"{p:.3g}" for p in lattice["lag_poles"])
            click.echo(f"lattice: {lattice['panels']} panels ({lattice['volumes']} volumes x {lattice['spanwise']} x "
                       f"{lattice['chordwise']}, both halves), {lattice['lag_states']} lag states; Roger's fit: poles {poles} "
                       f"(k = omega b / U, b = {lattice['reference_semichord_m']:.4g} m), error {100 * lattice['fit_error']:.1f} %")
    if result.basis is not None:
        click.echo(f"basis: {result.basis.describe()}")
    click.echo("")
    click.echo(f"{'mode':>4}  {'f(0) Hz':>9}  {'g min':>8}  {'g max':>8}  shape at 0 m/s")
    for m, name in enumerate(result.mode_names):
        g = result.g[:, m]
        click.echo(last_column(f"{m + 1:>4}  {result.start_frequencies_hz[m]:>9.3f}  {g.min():>8.4f}  {g.max():>8.4f}  ", name))
    click.echo("  f(0): frequency at 0 m/s with the air's apparent mass;")
    click.echo(f"  g = 2 Re(s)/|s| over {lo:g}-{hi:g} m/s (> 0 unstable)")
    click.echo("")
    if not result.crossings:
        click.echo("no flutter or divergence from 0 m/s to the top of the range")
    for c in result.crossings:
        for line in crossing_lines(result, c):
            click.echo(line)
    click.echo("")
    if result.critical:
        c = result.critical
        click.echo(f"critical speed: {c.speed:.2f} m/s, {c.kind}" + (f" at {c.frequency_hz:.3f} Hz" if c.kind == "flutter" else ""))
    else:
        click.echo("critical speed: none up to the top of the range")


def crossing_lines(result, c) -> list[str]:
    """A crossing: kind, speed (m/s), frequency (Hz); its tracked mode's shape at 0 m/s and its shape there."""
    what = "onset" if c.onset else "recovery"
    where = " (below the range)" if result.below_range(c) else ""
    freq = f", {c.frequency_hz:.3f} Hz" if c.kind == "flutter" else ""
    lines = [f"  {c.kind} {what} at {c.speed:.2f} m/s{freq}{where}"]
    labels = [f"shape of mode {c.mode + 1} at 0 m/s:"] if c.mode is not None else []
    labels.append(f"shape at the {what}:")
    pad = max(map(len, labels)) + 1
    names = ([result.mode_names[c.mode]] if c.mode is not None else []) + [result.crossing_name(c)]
    lines += [last_column(f"      {label:<{pad}}", name) for label, name in zip(labels, names)]
    return lines
