#!/usr/bin/python3
"""A SCPI client not written here: PyVISA with its pure-Python backend (pyvisa-py) talks to
`accelcal sim-server`. Usage: pyvisa_client.py PORT. Prints what it saw as JSON."""
import json
import sys

import pyvisa


def main():
    port = int(sys.argv[1])
    rm = pyvisa.ResourceManager("@py")
    dmm = rm.open_resource(f"TCPIP::127.0.0.1::{port}::SOCKET", read_termination="\n",
                           write_termination="\n", timeout=5000)
    identity = dmm.query("*IDN?")
    dmm.write("*CLS")
    dmm.write("CONF:VOLT:DC 1")
    dmm.write("VOLT:DC:NPLC 1")
    dmm.write("SAMP:COUN 5")
    error = dmm.query("SYST:ERR?")
    readings = dmm.query_ascii_values("READ?")
    dmm.write("FROB:NICATE")
    bad = dmm.query("SYST:ERR?")
    dmm.close()
    print(json.dumps({"identity": identity, "error": error, "readings": readings,
                      "after_bad_command": bad}))


if __name__ == "__main__":
    main()
