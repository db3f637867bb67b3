#!/usr/bin/env python3
"""Plots of one ascent flight.

Usage: plot_flight.py DIR

Reads DIR/trajectory.csv and DIR/events.csv (written by `ascent run`, described in
docs/outputs.md) and writes into DIR:

  height.png                         height above launch (and above the ellipsoid) vs time
  speed_mach.png                     Earth-relative speed, airspeed and Mach number vs time
  dynamic_pressure_acceleration.png  dynamic pressure and sensed acceleration vs time
  height_downrange.png               height above launch vs downrange distance
  ground_track.png                   geodetic latitude vs longitude
  mass_thrust.png                    mass and thrust vs time

Events (lift-off, rail exit, burnouts, apogee, parachutes, impact, ...) are marked with dotted
vertical lines on the time plots and with labelled markers on the others. The event states are
merged into the curves, so an apogee or impact between two output samples lies on the curve.

Needs Python 3 and matplotlib only (Agg backend, no display). Exit status: 0 on success, 2 with one
message on standard error if a file is missing or malformed, or the arguments are wrong.
"""

import csv
import math
import os
import sys

REQUIRED = [
    "time_s", "stage", "latitude_deg", "longitude_deg", "altitude_m", "height_above_launch_m",
    "downrange_m", "v_m_s", "airspeed_m_s", "mach", "dynamic_pressure_Pa", "acceleration_g",
    "mass_kg", "thrust_N",
]

# Events shown on the plots, with their display names; the others (start, ignition at t = 0,
# parachute triggers, steering switches) would only crowd them.
SHOWN = {
    "liftoff": "lift-off",
    "rail_exit": "rail exit",
    "ignition": "ignition",
    "burnout": "burnout",
    "booster_jettison": "jettison",
    "stage_separation": "separation",
    "fairing_jettison": "fairing",
    "mach_one": "Mach 1",
    "max_dynamic_pressure": "max q",
    "apogee": "apogee",
    "parachute_deployed": "deployed",
    "orbit_insertion": "orbit insertion",
    "impact": "impact",
    "end_time": "end",
}


class InputError(Exception):
    pass



def save_png(fig, path, dpi):
    """Writes the figure to a new file beside `path`, then renames it over `path`: a symbolic link
    planted at `path` is replaced, never followed, and an interrupted run leaves no half-written
    image (the command's own result files are written the same way)."""
    import tempfile
    folder, name = os.path.split(path)
    fd, part = tempfile.mkstemp(prefix="." + name + ".", suffix=".part", dir=folder or ".")
    try:
        with os.fdopen(fd, "wb") as out:
            fig.savefig(out, format="png", dpi=dpi)
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(part, 0o666 & ~mask)  # mkstemp's file is private; a plot is not
        os.replace(part, path)
    except BaseException:
        if os.path.exists(part):
            os.remove(part)
        raise

def read_table(path, leading=()):
    """Reads a CSV file written by ascent: returns (text columns, numeric columns) as dicts of
    lists. `leading` names the text columns (events.csv: event, label); all others are numbers."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: error: file not found")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"{path}: error: cannot read the file ({e})")
    if not rows:
        raise InputError(f"{path}: error: empty file (expected a header row)")
    header = [name.strip() for name in rows[0]]
    missing = [name for name in list(leading) + REQUIRED if name not in header]
    if missing:
        raise InputError(f"{path}:1: error: missing column(s) {', '.join(missing)}")
    text = {name: [] for name in leading}
    numbers = {name: [] for name in header if name not in leading}
    for line_number, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != len(header):
            raise InputError(f"{path}:{line_number}: error: expected {len(header)} fields, "
                             f"found {len(row)}")
        for column, (name, field) in enumerate(zip(header, row), start=1):
            if name in text:
                text[name].append(field)
                continue
            try:
                numbers[name].append(float(field))
            except ValueError:
                raise InputError(f"{path}:{line_number}: error: column {column} ({name}): "
                                 f"expected a number, found '{field}'")
    return text, numbers


def load(directory):
    if not os.path.isdir(directory):
        raise InputError(f"{directory}: error: no such directory (expected the output folder of "
                         "`ascent run`, with trajectory.csv and events.csv)")
    _, trajectory = read_table(os.path.join(directory, "trajectory.csv"))
    labels, events = read_table(os.path.join(directory, "events.csv"), ("event", "label"))
    n_samples = len(trajectory["time_s"])
    n_events = len(events["time_s"])
    if n_samples + n_events == 0:
        raise InputError(f"{directory}: error: trajectory.csv and events.csv have no data rows")
    # The curves: samples and event states in time order (an event after a sample at equal time).
    points = [(trajectory["time_s"][i], 0, i) for i in range(n_samples)]
    points += [(events["time_s"][i], 1, i) for i in range(n_events)]
    points.sort()
    series = {name: [] for name in REQUIRED}
    for _, source, i in points:
        table = events if source else trajectory
        for name in REQUIRED:
            series[name].append(table[name][i])
    marks = []
    free_flight = "liftoff" not in labels["event"]
    for i in range(n_events):
        kind = labels["event"][i]
        if kind == "start" and free_flight:
            marks.append(("start", {key: events[key][i] for key in REQUIRED}))
            continue
        if kind not in SHOWN:
            continue
        if kind == "ignition" and events["time_s"][i] == 0.0:
            continue
        name = SHOWN[kind]
        label = labels["label"][i]
        if label and kind in ("burnout", "booster_jettison", "stage_separation", "ignition",
                              "parachute_deployed"):
            name = f"{label} {name}"
        marks.append((name, {key: events[key][i] for key in REQUIRED}))
    return series, marks


def group_marks(marks, key, span):
    """Merges marks closer than 1.5 % of the axis span in `key` into one label."""
    groups = []
    for name, state in sorted(marks, key=lambda m: m[1][key]):
        if groups and state[key] - groups[-1][1][key] < 0.015 * span:
            groups[-1][0].append(name)
        else:
            groups.append(([name], state))
    return [(", ".join(names), state) for names, state in groups]


def mark_times(axis, marks, span):
    """Dotted vertical lines at the events, labelled at the top of the axis."""
    import matplotlib.transforms as transforms

    blend = transforms.blended_transform_factory(axis.transData, axis.transAxes)
    for name, state in group_marks(marks, "time_s", span):
        t = state["time_s"]
        axis.axvline(t, color="0.45", linestyle=":", linewidth=0.9, zorder=1)
        axis.text(t, 0.985, " " + name, transform=blend, rotation=90, va="top", ha="right",
                  fontsize=7, color="0.25", clip_on=True)


def mark_points(axis, marks, x_key, y_key, x_values, y_values, x_scale=1.0, y_scale=1.0):
    """Labelled markers at the events; events closer than 2 % of both axis spans share a label."""
    x_span = (max(x_values) - min(x_values)) * x_scale or 1.0
    y_span = (max(y_values) - min(y_values)) * y_scale or 1.0
    groups = []
    for name, state in marks:
        x, y = state[x_key] * x_scale, state[y_key] * y_scale
        for group in groups:
            if abs(x - group[1]) < 0.02 * x_span and abs(y - group[2]) < 0.02 * y_span:
                group[0].append(name)
                break
        else:
            groups.append(([name], x, y))
    axis.plot([state[x_key] * x_scale for _, state in marks],
              [state[y_key] * y_scale for _, state in marks], "o", color="tab:red", markersize=4,
              linestyle="none", zorder=3)
    # Each label takes the first place beside its marker where it overlaps no label placed before
    # (measured on the drawn figure, so after the final layout).
    figure = axis.figure
    figure.tight_layout()
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    frame = axis.get_window_extent(renderer)
    places = [(5, 3, "left", "bottom"), (5, -3, "left", "top"), (-5, 3, "right", "bottom"),
              (-5, -3, "right", "top"), (5, 14, "left", "bottom"), (5, -14, "left", "top")]
    placed = []
    for names, x, y in groups:
        for dx, dy, ha, va in places:
            label = axis.annotate(", ".join(names), (x, y), textcoords="offset points",
                                  xytext=(dx, dy), ha=ha, va=va, fontsize=7, color="0.2")
            box = label.get_window_extent(renderer)
            inside = (box.x0 >= frame.x0 and box.x1 <= frame.x1 and box.y0 >= frame.y0
                      and box.y1 <= frame.y1)
            if inside and not any(box.overlaps(other) for other in placed):
                break
            label.remove()
        else:
            dx, dy, ha, va = places[0]
            label = axis.annotate(", ".join(names), (x, y), textcoords="offset points",
                                  xytext=(dx, dy), ha=ha, va=va, fontsize=7, color="0.2")
            box = label.get_window_extent(renderer)
        placed.append(box)


def time_axis(series):
    """Time in seconds, or minutes for flights longer than an hour."""
    t_end = max(series["time_s"]) if series["time_s"] else 0.0
    if t_end > 3600.0:
        return 1.0 / 60.0, "time, min"
    return 1.0, "time, s"


def length_unit(values):
    return (1e-3, "km") if values and max(abs(v) for v in values) > 20e3 else (1.0, "m")


def plot_all(directory, series, marks):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t_scale, t_label = time_axis(series)
    t = [v * t_scale for v in series["time_s"]]
    span = max(t) - min(t)
    span = span if span > 0 else 1.0
    marks_scaled = [(name, dict(state, time_s=state["time_s"] * t_scale)) for name, state in marks]

    def time_marks(axis):
        mark_times(axis, marks_scaled, span)

    def save(fig, name):
        fig.tight_layout()
        save_png(fig, os.path.join(directory, name), 120)
        plt.close(fig)

    # Height vs time.
    h_scale, h_unit = length_unit(series["altitude_m"])
    fig, ax = plt.subplots(figsize=(9, 5.5))
    ax.plot(t, [v * h_scale for v in series["height_above_launch_m"]], color="tab:blue",
            label="above launch")
    ax.plot(t, [v * h_scale for v in series["altitude_m"]], color="tab:blue", linestyle="--",
            linewidth=0.8, label="above the ellipsoid")
    ax.set_xlabel(t_label)
    ax.set_ylabel(f"height, {h_unit}")
    ax.set_title("Height")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower center", fontsize=8)
    time_marks(ax)
    save(fig, "height.png")

    # Speed and Mach vs time.
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(9, 7))
    top.plot(t, series["v_m_s"], color="tab:blue", label="Earth-relative speed")
    top.plot(t, series["airspeed_m_s"], color="tab:cyan", linestyle="--", linewidth=0.8,
             label="airspeed")
    top.set_ylabel("speed, m/s")
    top.set_title("Speed and Mach number")
    top.grid(True, alpha=0.3)
    top.legend(loc="center right", fontsize=8)
    time_marks(top)
    bottom.plot(t, series["mach"], color="tab:orange")
    bottom.set_ylabel("Mach number, -")
    bottom.set_xlabel(t_label)
    bottom.grid(True, alpha=0.3)
    time_marks(bottom)
    save(fig, "speed_mach.png")

    # Dynamic pressure and acceleration vs time.
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(9, 7))
    top.plot(t, [q * 1e-3 for q in series["dynamic_pressure_Pa"]], color="tab:purple")
    top.set_ylabel("dynamic pressure, kPa")
    top.set_title("Dynamic pressure and sensed acceleration")
    top.grid(True, alpha=0.3)
    time_marks(top)
    bottom.plot(t, series["acceleration_g"], color="tab:green")
    bottom.set_ylabel("acceleration, g (9.80665 m/s²)")
    bottom.set_xlabel(t_label)
    bottom.grid(True, alpha=0.3)
    time_marks(bottom)
    save(fig, "dynamic_pressure_acceleration.png")

    # Height vs downrange.
    d_scale, d_unit = length_unit(series["downrange_m"])
    fig, ax = plt.subplots(figsize=(9, 5.5))
    ax.plot([v * d_scale for v in series["downrange_m"]],
            [v * h_scale for v in series["height_above_launch_m"]], color="tab:blue")
    ax.set_xlabel(f"downrange (geodesic from the launch point), {d_unit}")
    ax.set_ylabel(f"height above launch, {h_unit}")
    ax.set_title("Height vs downrange")
    ax.grid(True, alpha=0.3)
    mark_points(ax, marks, "downrange_m", "height_above_launch_m", series["downrange_m"],
                series["height_above_launch_m"], d_scale, h_scale)
    save(fig, "height_downrange.png")

    # Ground track: the track's own extent when it is small, the whole world when it is not (the
    # line is broken where it crosses the antimeridian).
    lat = series["latitude_deg"]
    lon = series["longitude_deg"]
    world = max(lon) - min(lon) > 30.0 or max(lat) - min(lat) > 30.0
    fig, ax = plt.subplots(figsize=(11, 6.2) if world else (8, 7))
    broken_lon, broken_lat = [lon[0]], [lat[0]]
    for i in range(1, len(lon)):
        if abs(lon[i] - lon[i - 1]) > 180.0:
            broken_lon.append(float("nan"))
            broken_lat.append(float("nan"))
        broken_lon.append(lon[i])
        broken_lat.append(lat[i])
    ax.plot(broken_lon, broken_lat, color="tab:blue")
    ax.set_xlabel("longitude, deg (east positive)")
    ax.set_ylabel("geodetic latitude, deg (north positive)")
    ax.set_title("Ground track")
    ax.grid(True, alpha=0.3)
    if world:
        ax.set_xlim(-180.0, 180.0)
        ax.set_ylim(-90.0, 90.0)
        ax.set_xticks(range(-180, 181, 30))
        ax.set_yticks(range(-90, 91, 30))
        ax.set_aspect("equal")
    else:
        # Equal distances along both axes at the track's mean latitude.
        mean_lat = sum(lat) / len(lat)
        ax.set_aspect(1.0 / max(math.cos(math.radians(mean_lat)), 0.1), adjustable="datalim")
    ax.ticklabel_format(useOffset=False)
    mark_points(ax, marks, "longitude_deg", "latitude_deg", lon, lat)
    save(fig, "ground_track.png")

    # Mass and thrust vs time; zoomed on the powered flight when it is a small part of the flight
    # (mass and thrust are constant afterwards).
    thrust = series["thrust_N"]
    mass = series["mass_kg"]
    changing = [i for i in range(1, len(t))
                if thrust[i] != 0.0 or thrust[i - 1] != 0.0 or mass[i] != mass[i - 1]]
    t_last = t[changing[-1]] if changing else t[-1]
    zoom = changing and t_last - t[0] < 0.4 * span
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(9, 7))
    top.plot(t, mass, color="tab:brown")
    top.set_ylabel("mass, kg")
    top.set_title("Mass and thrust" + (" (powered flight; constant afterwards)" if zoom else ""))
    top.grid(True, alpha=0.3)
    f_scale, f_unit = (1e-3, "kN") if max(abs(f) for f in thrust) > 20e3 else (1.0, "N")
    bottom.plot(t, [f * f_scale for f in thrust], color="tab:red")
    bottom.set_ylabel(f"thrust, {f_unit}")
    bottom.set_xlabel(t_label)
    bottom.grid(True, alpha=0.3)
    if zoom:
        end = t[0] + 1.25 * (t_last - t[0])
        bottom.set_xlim(t[0] - 0.02 * (end - t[0]), end)
        shown = [(n, st) for n, st in marks_scaled if st["time_s"] <= end]
        for axis in (top, bottom):
            mark_times(axis, shown, end - t[0])
    else:
        time_marks(top)
        time_marks(bottom)
    save(fig, "mass_thrust.png")


def main(argv):
    if len(argv) != 2:
        print("usage: plot_flight.py DIR (the output folder of `ascent run`)", file=sys.stderr)
        return 2
    directory = argv[1]
    try:
        series, marks = load(directory)
    except InputError as e:
        print(e, file=sys.stderr)
        return 2
    try:
        plot_all(directory, series, marks)
    except ImportError as e:
        print(f"plot_flight.py: error: matplotlib is needed ({e})", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"{directory}: error: cannot write the plots ({e})", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
