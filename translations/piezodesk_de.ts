<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>piezo::ui::LivePlot</name>
    <message>
        <location filename="../ui/live_plot.cpp" line="51"/>
        <source>device time [s]</source>
        <translation>Gerätezeit [s]</translation>
    </message>
    <message>
        <location filename="../ui/live_plot.cpp" line="52"/>
        <source>displacement [nm]</source>
        <translation>Auslenkung [nm]</translation>
    </message>
    <message>
        <location filename="../ui/live_plot.cpp" line="53"/>
        <source>output [V]</source>
        <translation>Ausgang [V]</translation>
    </message>
    <message>
        <location filename="../ui/live_plot.cpp" line="64"/>
        <source>displacement</source>
        <translation>Auslenkung</translation>
    </message>
    <message>
        <location filename="../ui/live_plot.cpp" line="72"/>
        <source>output voltage</source>
        <translation>Ausgangsspannung</translation>
    </message>
</context>
<context>
    <name>piezo::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="42"/>
        <source>PiezoDesk</source>
        <translation>PiezoDesk</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="45"/>
        <source>Connection</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="47"/>
        <source> Controller </source>
        <translation> Steuerung </translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="49"/>
        <source>sim[?profile=paper&amp;speed=10&amp;seed=1], tcp://HOST[:PORT] or serial:/dev/ttyUSB0[?baud=115200]</source>
        <translation>sim[?profile=paper&amp;speed=10&amp;seed=1], tcp://HOST[:PORT] oder serial:/dev/ttyUSB0[?baud=115200]</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="52"/>
        <location filename="../ui/main_window.cpp" line="197"/>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="68"/>
        <source>STOP  (all to 0 V)</source>
        <translation>STOPP  (alle auf 0 V)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="69"/>
        <source>Emergency stop: every channel to open loop and 0 V at its slew limit (Esc)</source>
        <translation>Not-Aus: jeder Kanal in den offenen Regelkreis und mit seiner Anstiegsgrenze auf 0 V (Esc)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="77"/>
        <source>EMERGENCY STOP: every output ramped to 0 V</source>
        <translation>NOT-AUS: alle Ausgänge auf 0 V gefahren</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="77"/>
        <source>emergency stop failed: %1</source>
        <translation>Not-Aus fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="90"/>
        <location filename="../ui/main_window.cpp" line="125"/>
        <source>Output</source>
        <translation>Ausgang</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="94"/>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="99"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="101"/>
        <source>0-150 V; the DAC resolves 2.29 mV</source>
        <translation>0-150 V; der DAC löst 2,29 mV auf</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="102"/>
        <source>Voltage</source>
        <translation>Spannung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="104"/>
        <source>Apply</source>
        <translation>Anwenden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="106"/>
        <source>0 V</source>
        <translation>0 V</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="112"/>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="124"/>
        <source>Displacement</source>
        <translation>Auslenkung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="126"/>
        <source>Device time</source>
        <translation>Gerätezeit</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="129"/>
        <source>Events</source>
        <translation>Ereignisse</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="140"/>
        <source>Channel 1 (%1)</source>
        <translation>Kanal 1 (%1)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="158"/>
        <source>Channel %1 (%2)</source>
        <translation>Kanal %1 (%2)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="163"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="178"/>
        <source>connecting to %1</source>
        <translation>verbinde mit %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="187"/>
        <source>channel %1 set to %2 V</source>
        <translation>Kanal %1 auf %2 V gesetzt</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="196"/>
        <source>Disconnected</source>
        <translation>Getrennt</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="201"/>
        <source>Connecting…</source>
        <translation>Verbinde…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="202"/>
        <location filename="../ui/main_window.cpp" line="207"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="206"/>
        <source>Link lost: reconnecting…</source>
        <translation>Verbindung verloren: verbinde neu…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="211"/>
        <source>Connected: %1</source>
        <translation>Verbunden: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="212"/>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="240"/>
        <source>Control: this window</source>
        <translation>Steuerung: dieses Fenster</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="240"/>
        <source>Read-only: another host holds control</source>
        <translation>Nur lesen: ein anderer Rechner hat die Steuerung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="256"/>
        <source>channel %1: %2 records lost by the recorder (gap in the plot)</source>
        <translation>Kanal %1: %2 Datensätze vom Rekorder verloren (Lücke im Plot)</translation>
    </message>
</context>
</TS>
