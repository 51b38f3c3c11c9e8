#!/usr/bin/env python3
"""Step test on a PC/104 piezo controller (or piezosim) from Python, with PyVISA.

Connects over the SCPI socket, takes the control lock, runs a voltage step on the
device (the device times it, not this script), reads the recorder's binary blocks,
decodes their 16-byte header and 24-byte records with numpy and writes a CSV.

    piezosim --port 5025 &
    python3 examples/pyvisa_step.py --resource TCPIP::127.0.0.1::5025::SOCKET --csv step.csv

Needs pyvisa with the pyvisa-py backend and numpy (Debian: python3-pyvisa-py
python3-numpy). The protocol is docs/protocol.md.
"""
import argparse
import sys
import time

import numpy as np
import pyvisa

# docs/protocol.md, "Recorder": little-endian, packed.
HEADER = np.dtype([("first", "<u8"), ("count", "<u4"), ("lost", "<u4")])
RECORD = np.dtype([("tick", "<u8"), ("volts", "<f4"), ("dac", "<u2"), ("counts", "<i4"),
                   ("setpoint", "<f4"), ("mode", "u1"), ("reserved", "u1")])
assert HEADER.itemsize == 16 and RECORD.itemsize == 24


def check(inst, what):
    """Raises with the device's own words when the error queue holds an error."""
    errors = inst.query("SYST:ERR:ALL?")
    if not errors.startswith("0,"):
        raise RuntimeError(f"{what}: the device said {errors}")


def read_block(inst, channel):
    """One REC<n>:DATA? block: (header, records) as numpy arrays."""
    payload = inst.query_binary_values(f"REC{channel}:DATA?", datatype="B", container=bytes,
                                       header_fmt="ieee", expect_termination=True)
    header = np.frombuffer(payload, dtype=HEADER, count=1)[0]
    records = np.frombuffer(payload, dtype=RECORD, offset=HEADER.itemsize)
    if len(records) != header["count"]:
        raise RuntimeError(f"block holds {len(records)} records, header says {header['count']}")
    return header, records


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--resource", default="TCPIP::127.0.0.1::5025::SOCKET")
    ap.add_argument("--channel", type=int, default=1)
    ap.add_argument("--u1", type=float, default=60.0, help="step to this voltage (0-150 V)")
    ap.add_argument("--delay", type=float, default=0.2, help="seconds at 0 V before the step")
    ap.add_argument("--hold", type=float, default=1.0, help="seconds at u1")
    ap.add_argument("--decimation", type=int, default=1, help="one record every N servo ticks")
    ap.add_argument("--csv", default="step.csv")
    args = ap.parse_args()
    if not 0.0 <= args.u1 <= 150.0:
        sys.exit(f"--u1 {args.u1} V outside 0..150 V")

    rm = pyvisa.ResourceManager("@py")
    inst = rm.open_resource(args.resource, read_termination="\n", write_termination="\n",
                            timeout=5000)
    ch = args.channel
    try:
        print("connected:", inst.query("*IDN?"))
        inst.write("SYST:LOCK ON")
        if inst.query("SYST:LOCK?") != "1":
            sys.exit("another host holds the control lock (SYST:LOCK:OWN? says "
                     + inst.query("SYST:LOCK:OWN?") + ")")
        rate = float(inst.query("SYST:RATE?"))
        offset, scale = (float(v) for v in inst.query(f"CAL{ch}:OFFS?;SCAL?").split(";"))
        inst.write(f"SOUR{ch}:VOLT 0;:REC:DEC {args.decimation};:REC:STAT ON")
        check(inst, "configuring")
        while read_block(inst, ch)[0]["count"] > 0:  # skip what was recorded before
            pass
        inst.write(f"SEQ{ch}:STEP 0,{args.u1},{args.delay},{args.hold}")
        check(inst, "starting the step")

        blocks, lost = [], 0
        while True:
            done = inst.query(f"SEQ{ch}:STAT?") != "RUNNING"
            header, records = read_block(inst, ch)
            lost += int(header["lost"])
            blocks.append(records)
            if done:
                break
            time.sleep(0.05)
        data = np.concatenate(blocks)
    finally:
        inst.write(f"SEQ{ch}:ABOR;:SOUR{ch}:VOLT 0;:SYST:LOCK OFF")  # leave the stack at 0 V
        inst.close()

    t = data["tick"] / rate
    position = (data["counts"] - offset) * scale
    np.savetxt(args.csv, np.column_stack([t, data["volts"], data["dac"], data["counts"], position]),
               delimiter=",", header="t_s,volts,dac_code,counts,position_nm", comments="",
               fmt=["%.6f", "%.6f", "%d", "%d", "%.3f"])
    after = t >= t[0] + args.delay + 0.5 * args.hold
    print(f"{len(data)} records over {t[-1] - t[0]:.3f} s, {lost} lost; "
          f"output {data['volts'][-1]:.3f} V, position {position[after].mean():.1f} nm "
          f"in the second half of the hold; wrote {args.csv}")
    return 0 if lost == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
