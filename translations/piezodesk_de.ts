<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/report.cpp" line="172"/>
        <source>(no run reached a device)</source>
        <translation>(kein Lauf hat ein Gerät erreicht)</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="156"/>
        <source>PiezoDesk session report</source>
        <translation>PiezoDesk-Sitzungsbericht</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="173"/>
        <source>&lt;h1&gt;PiezoDesk session report&lt;/h1&gt;</source>
        <translation>&lt;h1&gt;PiezoDesk-Sitzungsbericht&lt;/h1&gt;</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="179"/>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="179"/>
        <source>Device</source>
        <translation>Gerät</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="181"/>
        <source>Written</source>
        <translation>Erstellt</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="182"/>
        <source>Software</source>
        <translation>Software</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="183"/>
        <source>Runs</source>
        <translation>Läufe</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="185"/>
        <source>&lt;h2&gt;Runs&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Läufe&lt;/h2&gt;</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="187"/>
        <source>run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="187"/>
        <source>kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="187"/>
        <source>channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="188"/>
        <source>status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="188"/>
        <source>started</source>
        <translation>gestartet</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="188"/>
        <source>result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="214"/>
        <source>Parameters of run %1</source>
        <translation>Parameter von Lauf %1</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="229"/>
        <source>Warnings: %1</source>
        <translation>Warnungen: %1</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="207"/>
        <source>Figure %1: %2</source>
        <translation>Abbildung %1: %2</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="80"/>
        <source>parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="80"/>
        <location filename="../ui/report.cpp" line="81"/>
        <source>value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="257"/>
        <source>Model for control:</source>
        <translation>Modell für die Regelung:</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="258"/>
        <source>none chosen (eq. (1) at eq. (2)&apos;s gain)</source>
        <translation>keines gewählt (Gl. (1) mit der Verstärkung von Gl. (2))</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="261"/>
        <source>&lt;h3&gt;PID trials, newest first&lt;/h3&gt;</source>
        <translation>&lt;h3&gt;PID-Versuche, neueste zuerst&lt;/h3&gt;</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="291"/>
        <location filename="../ui/report.cpp" line="322"/>
        <source>%1: the report could not be written</source>
        <translation>%1: Der Bericht konnte nicht geschrieben werden</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="314"/>
        <source>PiezoDesk session report — %1</source>
        <translation>PiezoDesk-Sitzungsbericht — %1</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="317"/>
        <source>page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="232"/>
        <source>%1 against %2</source>
        <translation>%1 über %2</translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="293"/>
        <source>%1: the file name must end in .png, .svg or .pdf</source>
        <translation>%1: Der Dateiname muss auf .png, .svg oder .pdf enden</translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="298"/>
        <source>plot size %1 x %2 mm: each side must be 10..2000 mm</source>
        <translation>Diagrammgröße %1 x %2 mm: jede Seite muss 10..2000 mm betragen</translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="308"/>
        <source>%1 could not be written</source>
        <translation>%1 konnte nicht geschrieben werden</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="160"/>
        <source>channel %1: %2 V is outside 0..150 V</source>
        <translation>Kanal %1: %2 V liegt außerhalb von 0..150 V</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="167"/>
        <source>channel %1: DAC code %2 is outside 0..65535</source>
        <translation>Kanal %1: DAC-Code %2 liegt außerhalb von 0..65535</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="174"/>
        <source>channel %1: slew %2 V/s is outside (0, 1e6]</source>
        <translation>Kanal %1: Anstiegsrate %2 V/s liegt außerhalb von (0, 1e6]</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="239"/>
        <source>overview of %1 channels: 1..%2</source>
        <translation>Übersicht über %1 Kanäle: 1..%2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="277"/>
        <source>channel %1: %2</source>
        <translation>Kanal %1: %2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="279"/>
        <source>channel %1: setpoint weights b and c must lie in 0..1, not %2 and %3</source>
        <translation>Kanal %1: Die Sollwertgewichte b und c müssen in 0..1 liegen, nicht %2 und %3</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="311"/>
        <source>channel %1: reference path refused: %2</source>
        <translation>Kanal %1: Referenzpfad abgelehnt: %2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="330"/>
        <source>channel %1: the reference path could not be read back: %2</source>
        <translation>Kanal %1: Der Referenzpfad ließ sich nicht zurücklesen: %2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="335"/>
        <source>channel %1: the device reads back another reference path than was sent</source>
        <translation>Kanal %1: Das Gerät liest einen anderen Referenzpfad zurück als gesendet</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="377"/>
        <source>channel %1: setpoint is not a number</source>
        <translation>Kanal %1: Der Sollwert ist keine Zahl</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="394"/>
        <source>channel %1: target %2 nm is not a position within +-1 mm</source>
        <translation>Kanal %1: Ziel %2 nm ist keine Position innerhalb von ±1 mm</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="420"/>
        <source>channel %1: velocity %2 nm/s outside 0..1e7 nm/s</source>
        <translation>Kanal %1: Geschwindigkeit %2 nm/s außerhalb von 0..1e7 nm/s</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="424"/>
        <source>channel %1: acceleration %2 nm/s² outside 0..1e9</source>
        <translation>Kanal %1: Beschleunigung %2 nm/s² außerhalb von 0..1e9</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="429"/>
        <source>channel %1: on-target window must be 0..1e5 nm and its time 0..3600 s</source>
        <translation>Kanal %1: das Zielfenster muss 0..1e5 nm und seine Zeit 0..3600 s betragen</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="434"/>
        <location filename="../core/device/controller.cpp" line="491"/>
        <source>channel %1: limits %2..%3 nm: need min &lt; max within +-1 mm</source>
        <translation>Kanal %1: Grenzen %2..%3 nm: nötig ist Min &lt; Max innerhalb von ±1 mm</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="502"/>
        <location filename="../core/device/controller.cpp" line="516"/>
        <location filename="../core/device/controller.cpp" line="522"/>
        <location filename="../core/device/controller.cpp" line="535"/>
        <source>manipulator %1: 1..%2</source>
        <translation>Manipulator %1: 1..%2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="505"/>
        <source>manipulator %1: target %2 nm is not a position within +-1 mm</source>
        <translation>Manipulator %1: Ziel %2 nm ist keine Position innerhalb von ±1 mm</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="546"/>
        <location filename="../core/device/controller.cpp" line="553"/>
        <location filename="../core/device/controller.cpp" line="580"/>
        <source>register %1: 0..%2</source>
        <translation>Register %1: 0..%2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="601"/>
        <source>channel %1: hysteresis model: %2</source>
        <translation>Kanal %1: Hysteresemodell: %2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="615"/>
        <source>channel %1: the device holds a different hysteresis model than was sent (read back &apos;%2&apos;)</source>
        <translation>Kanal %1: Das Gerät hält ein anderes Hysteresemodell als gesendet (zurückgelesen &apos;%2&apos;)</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="645"/>
        <source>channel %1: position is not a number</source>
        <translation>Kanal %1: Die Position ist keine Zahl</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="679"/>
        <location filename="../core/device/controller.cpp" line="719"/>
        <source>channel %1: the increment must be &gt; 0</source>
        <translation>Kanal %1: Die Schrittweite muss &gt; 0 sein</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="686"/>
        <location filename="../core/device/controller.cpp" line="726"/>
        <source>channel %1: at least one cycle</source>
        <translation>Kanal %1: mindestens ein Zyklus</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="752"/>
        <source>coarse axis %1 does not exist: the axes are 1..%2 (M1 X ... M4 Z)</source>
        <translation>Grobachse %1 gibt es nicht: Die Achsen sind 1..%2 (M1 X ... M4 Z)</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="778"/>
        <source>coarse axis %1: %2 steps are more than one run makes (at most %3 either way)</source>
        <translation>Grobachse %1: %2 Schritte sind mehr, als ein Lauf macht (höchstens %3 in jede Richtung)</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="833"/>
        <source>coarse axis %1: %2 Hz is not a step frequency (at least %3 Hz, at most half the servo rate)</source>
        <translation>Grobachse %1: %2 Hz ist keine Schrittfrequenz (mindestens %3 Hz, höchstens die halbe Servorate)</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="847"/>
        <source>coarse axis %1: %2 V is outside 0..150 V</source>
        <translation>Grobachse %1: %2 V liegt außerhalb von 0..150 V</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="910"/>
        <source>coarse axis %1: this controller has no simulator-only true position (SIM:COAR:TRUE?): %2</source>
        <translation>Grobachse %1: Dieser Controller hat keine wahre Position, die nur der Simulator kennt (SIM:COAR:TRUE?): %2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="919"/>
        <source>recorder decimation must be &gt;= 1</source>
        <translation>Die Dezimierung des Rekorders muss &gt;= 1 sein</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="933"/>
        <source>record limit %1 outside 1..20000</source>
        <translation>Aufzeichnungsgrenze %1 außerhalb von 1..20000</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="947"/>
        <source>watchdog must be 0 (off) to 3600 s</source>
        <translation>Der Watchdog muss 0 (aus) bis 3600 s betragen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="34"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="37"/>
        <source>the window holds %1 samples; at least %2 are needed</source>
        <translation>Das Fenster enthält %1 Abtastwerte; mindestens %2 sind nötig</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="70"/>
        <source>the window spans a gap in the record (a new trace segment starts at %1 s): fits resume when a whole window follows it</source>
        <translation>Das Fenster überspannt eine Lücke in der Aufzeichnung (ein neues Kurvenstück beginnt bei %1 s): Die Fits werden fortgesetzt, sobald ein ganzes Fenster darauf folgt</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="79"/>
        <source>the window is not evenly sampled: the step at %1 s is %2 s against the sample time %3 s (the record rate changed)</source>
        <translation>Das Fenster ist nicht gleichmäßig abgetastet: Der Schritt bei %1 s beträgt %2 s gegenüber der Abtastzeit %3 s (die Aufzeichnungsrate hat sich geändert)</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="92"/>
        <source>the input is constant over the window (%1 V): excite the channel (staircase or sine)</source>
        <translation>Der Eingang ist über das Fenster konstant (%1 V): Den Kanal anregen (Treppe oder Sinus)</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="43"/>
        <source>closed</source>
        <translation>geschlossen</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="45"/>
        <source>open, PI inverse</source>
        <translation>offen, PI-Inverse</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="49"/>
        <source>open</source>
        <translation>offen</translation>
    </message>
</context>
<context>
    <name>SaturationText</name>
    <message>
        <location filename="../core/control/closed_loop.cpp" line="206"/>
        <source>saturates at both limits</source>
        <translation>sättigt an beiden Grenzen</translation>
    </message>
    <message>
        <location filename="../core/control/closed_loop.cpp" line="207"/>
        <source>saturates at the upper limit</source>
        <translation>sättigt an der oberen Grenze</translation>
    </message>
    <message>
        <location filename="../core/control/closed_loop.cpp" line="208"/>
        <source>saturates at the lower limit</source>
        <translation>sättigt an der unteren Grenze</translation>
    </message>
    <message>
        <location filename="../core/control/closed_loop.cpp" line="209"/>
        <source>saturates in the slew limit</source>
        <translation>sättigt in der Anstiegsbegrenzung</translation>
    </message>
    <message>
        <location filename="../core/control/closed_loop.cpp" line="213"/>
        <source>%1 from %2 s to %3 s (%4 s in all)</source>
        <translation>%1 von %2 s bis %3 s (insgesamt %4 s)</translation>
    </message>
    <message>
        <location filename="../core/control/closed_loop.cpp" line="215"/>
        <source>%1 (%2 s in all)</source>
        <translation>%1 (insgesamt %2 s)</translation>
    </message>
</context>
<context>
    <name>piezo::control::Tuning</name>
    <message>
        <location filename="../core/control/tuning.cpp" line="477"/>
        <source>%1 (%2 codes below, %3 above the rest output)</source>
        <translation>%1 (%2 Codes unter, %3 über dem Ruheausgang)</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="537"/>
        <source>the paper&apos;s gains, section IV-C</source>
        <translation>die Verstärkungen des Artikels, Abschnitt IV-C</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="556"/>
        <source>SIMC PI on K = %1, τ = %2 s, θ = %3 s, τc = θ</source>
        <translation>SIMC-PI auf K = %1, τ = %2 s, θ = %3 s, τc = θ</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="617"/>
        <source>widest crossover with PM &gt;= %1° and Ms &lt;= %2</source>
        <translation>größte Durchtrittsfrequenz mit PM &gt;= %1° und Ms &lt;= %2</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="654"/>
        <source>overshoot &lt;= %1 %, undershoot &lt;= %2 % and Ms &lt;= %3</source>
        <translation>Überschwingen &lt;= %1 %, Unterschwingen &lt;= %2 % und Ms &lt;= %3</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="656"/>
        <source>overshoot &lt;= %1 % and Ms &lt;= %2</source>
        <translation>Überschwingen &lt;= %1 % und Ms &lt;= %2</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="681"/>
        <source>min ITAE with %1</source>
        <translation>minimales ITAE mit %1</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="758"/>
        <source>input within %1..%2 x its final change (the range from the rest output, and once risen no lower than the stack comes back to through its hysteresis)</source>
        <translation>Eingang innerhalb %1..%2 x seiner Endänderung (der Bereich ab dem Ruhe-Ausgang, und nach dem Anstieg nicht tiefer, als der Stapel durch seine Hysterese zurückkommt)</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="764"/>
        <source>input within %1..%2 x its final change (the range from the rest output)</source>
        <translation>Eingang innerhalb des %1..%2-Fachen seiner Endänderung (der Bereich ab dem Ruheausgang)</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="768"/>
        <source>input &lt;= %1 x its final value</source>
        <translation>Eingang &lt;= %1-fach seines Endwerts</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="771"/>
        <source>feedback: min IAE of a load step with Ms &lt;= %1; reference: %2 impulses on a %3 s grid, undershoot &lt;= %4 %, overshoot &lt;= %5 %, %6</source>
        <translation>Rückführung: minimales IAE eines Lastsprungs mit Ms &lt;= %1; Führung: %2 Impulse auf einem %3-s-Raster, Unterschwingen &lt;= %4 %, Überschwingen &lt;= %5 %, %6</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="781"/>
        <source>within the range no reference path settles at the pace of the bound; the best in range settles in %1 s</source>
        <translation>innerhalb des Bereichs schwingt kein Führungspfad im Tempo der Schranke ein; der beste im Bereich schwingt in %1 s ein</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="788"/>
        <source>within the range no reference path keeps the undershoot &lt;= %1 %; the best in range dips %2 % and settles in %3 s</source>
        <translation>innerhalb des Bereichs hält kein Führungspfad das Unterschwingen &lt;= %1 %; der beste im Bereich taucht %2 % ab und schwingt in %3 s ein</translation>
    </message>
</context>
<context>
    <name>piezo::device::DeviceClient</name>
    <message>
        <location filename="../core/device/device_client.cpp" line="72"/>
        <source>cannot connect to %1: %2</source>
        <translation>Keine Verbindung zu %1: %2</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="80"/>
        <source>%1 did not identify itself: %2</source>
        <translation>%1 hat sich nicht identifiziert: %2</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="86"/>
        <source>reconnected to %1</source>
        <translation>Wieder verbunden mit %1</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="111"/>
        <source>disconnected</source>
        <translation>getrennt</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="154"/>
        <source>not connected</source>
        <translation>nicht verbunden</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="177"/>
        <source>unexpected data from the controller ignored</source>
        <translation>Unerwartete Daten vom Controller ignoriert</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="188"/>
        <source>malformed binary block</source>
        <translation>Fehlerhafter Binärblock</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="206"/>
        <source>%1: the controller gave no verdict (not authenticated?)</source>
        <translation>%1: Der Controller gab keine Rückmeldung (nicht authentifiziert?)</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="220"/>
        <source>controller: %1 (event %2)</source>
        <translation>Controller: %1 (Ereignis %2)</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="224"/>
        <source>%1 refused: %2</source>
        <translation>%1 abgelehnt: %2</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="230"/>
        <source>%1: unexpected verdict &apos;%2&apos;</source>
        <translation>%1: unerwartete Rückmeldung „%2“</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="241"/>
        <source>no answer to &apos;%1&apos; within %2 ms</source>
        <translation>Keine Antwort auf „%1“ innerhalb von %2 ms</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="257"/>
        <source>link to %1 lost: %2</source>
        <translation>Verbindung zu %1 verloren: %2</translation>
    </message>
</context>
<context>
    <name>piezo::device::RecorderStream</name>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="106"/>
        <source>cannot start the recorder: %1</source>
        <translation>Der Rekorder kann nicht gestartet werden: %1</translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="96"/>
        <source>cannot read the servo rate: %1</source>
        <translation>Die Servorate kann nicht gelesen werden: %1</translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="119"/>
        <source>cannot read channel %1&apos;s calibration: %2</source>
        <translation>Die Kalibrierung von Kanal %1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="201"/>
        <source>recorder read of channel %1 failed: %2</source>
        <translation>Lesen des Rekorders von Kanal %1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="206"/>
        <source>malformed recorder block from channel %1</source>
        <translation>Fehlerhafter Rekorderblock von Kanal %1</translation>
    </message>
</context>
<context>
    <name>piezo::experiment</name>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="348"/>
        <source>Initialization</source>
        <translation>Initialisierung</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="349"/>
        <source>0 V, read the displacement every 50 ms 100 times and average: the zero position (paper, section II).</source>
        <translation>Bei 0 V die Auslenkung 100-mal alle 50 ms lesen und mitteln: die Nullposition (Artikel, Abschnitt II).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="355"/>
        <source>Steady-state sweep</source>
        <translation>Stationäre Kennlinienmessung</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="356"/>
        <source>A staircase over the voltage range run by the device, each level averaged: the static curve of eq. (2) and the hysteresis loop of Fig. 5.</source>
        <translation>Eine vom Gerät gefahrene Treppe über den Spannungsbereich, jede Stufe gemittelt: die statische Kennlinie aus Gl. (2) und die Hystereseschleife aus Abb. 5.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="362"/>
        <source>Step test</source>
        <translation>Sprungversuch</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="363"/>
        <source>A voltage step run by the device, recorded every 10 ms until the response settles: the data TABLE I is identified from (paper, section III).</source>
        <translation>Ein vom Gerät gefahrener Spannungssprung, alle 10 ms aufgezeichnet, bis die Antwort eingeschwungen ist: die Daten, aus denen TABELLE I identifiziert wird (Artikel, Abschnitt III).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="369"/>
        <source>Open-loop verification</source>
        <translation>Verifikation im offenen Regelkreis</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="370"/>
        <source>Each target displacement is turned into a voltage by the inverse of the static curve (eq. (7)), applied, and compared with what the stack reaches (eqs. (8)-(9)).</source>
        <translation>Jede Zielauslenkung wird über die Umkehrung der statischen Kennlinie (Gl. (7)) in eine Spannung umgerechnet, angelegt und mit dem verglichen, was der Aktor erreicht (Gl. (8)-(9)).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="229"/>
        <source>Targets</source>
        <translation>Ziele</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="230"/>
        <source>Target outputs in sensor counts, comma separated (the paper&apos;s 17779 and 57220).</source>
        <translation>Zielausgänge in Sensor-Counts, durch Komma getrennt (die 17779 und 57220 des Artikels).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="377"/>
        <source>Closed-loop test</source>
        <translation>Test im geschlossenen Regelkreis</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="378"/>
        <source>The PID runs on the device against a reference; the measured response is compared with the simulation of the identified model (section IV-C, Fig. 6).</source>
        <translation>Der PID-Regler läuft auf dem Gerät gegen eine Führungsgröße; die gemessene Antwort wird mit der Simulation des identifizierten Modells verglichen (Abschnitt IV-C, Abb. 6).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="303"/>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="304"/>
        <source>The model the prediction simulates: NUM/DEN[:DELAY] or a file from piezoctl identify --format json (its recommended model); empty: eq. (1) at eq. (2)&apos;s gain.</source>
        <translation>Das Modell, das die Vorhersage simuliert: NUM/DEN[:DELAY] oder eine Datei von piezoctl identify --format json (deren empfohlenes Modell); leer: Gl. (1) mit der Verstärkung aus Gl. (2).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="308"/>
        <source>Reference path of a 2dof design, as piezoctl tune --method 2dof writes it: the setpoint filter Fr(s) as NUM/DEN[:DELAY], DC gain 1 (piezoctl simulate-pid --setpoint-filter). The device runs it for the step, and the prediction too. Empty: the PID alone.</source>
        <translation>Referenzpfad eines 2dof-Entwurfs, wie piezoctl tune --method 2dof ihn ausgibt: das Sollwertfilter Fr(s) als NUM/DEN[:DELAY], Gleichverstärkung 1 (piezoctl simulate-pid --setpoint-filter). Das Gerät führt ihn für den Sprung aus, die Vorhersage ebenso. Leer: der PID allein.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="313"/>
        <source>The 2dof design&apos;s feedforward Fu(s) as NUM/DEN or a constant A/B, DAC codes per count, added to the PID&apos;s output (piezoctl simulate-pid --feedforward-filter).</source>
        <translation>Die Vorsteuerung Fu(s) des 2dof-Entwurfs als NUM/DEN oder Konstante A/B, DAC-Codes je Count, zum Ausgang des PID addiert (piezoctl simulate-pid --feedforward-filter).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="118"/>
        <source>model: %1</source>
        <translation>Modell: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="126"/>
        <source>G(s) = %1</source>
        <translation>G(s) = %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="393"/>
        <source>Identification run</source>
        <translation>Identifikationslauf</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="165"/>
        <source>Samples</source>
        <translation>Abtastwerte</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="166"/>
        <source>Readings averaged into the zero position (paper, section II: 100).</source>
        <translation>Anzahl der Messwerte, die zur Nullposition gemittelt werden (Artikel, Abschnitt II: 100).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="167"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="288"/>
        <source>Period</source>
        <translation>Periode</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="168"/>
        <source>Time between readings (paper, section II: every 50 ms).</source>
        <translation>Zeit zwischen zwei Messwerten (Artikel, Abschnitt II: alle 50 ms).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="169"/>
        <source>Drift warning</source>
        <translation>Driftwarnung</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="170"/>
        <source>Warn when the position drifts by more than this during initialization (the paper gives no figure).</source>
        <translation>Warnen, wenn die Position während der Initialisierung um mehr als diesen Wert driftet (der Artikel nennt keinen Wert).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="181"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="211"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="292"/>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="182"/>
        <source>Output before the step (0-150 V).</source>
        <translation>Ausgang vor dem Sprung (0-150 V).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="183"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="213"/>
        <source>To</source>
        <translation>Bis</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="184"/>
        <source>Output after the step; the paper gives no level: half the range.</source>
        <translation>Ausgang nach dem Sprung; der Artikel nennt keine Höhe: der halbe Bereich.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="185"/>
        <source>Max duration</source>
        <translation>Maximale Dauer</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="186"/>
        <source>The record ends when the response settles or after this time (eq. (1) settles in about 322 s).</source>
        <translation>Die Aufzeichnung endet, wenn die Antwort eingeschwungen ist, spätestens nach dieser Zeit (Gl. (1) schwingt in etwa 322 s ein).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="188"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="301"/>
        <source>Sample time</source>
        <translation>Abtastzeit</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="189"/>
        <source>One record every sample time (paper, section II: 10 ms).</source>
        <translation>Eine Aufzeichnung pro Abtastzeit (Artikel, Abschnitt II: 10 ms).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="190"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="297"/>
        <source>Before the step</source>
        <translation>Vor dem Sprung</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="191"/>
        <source>Time at the first level before the step, for the offset.</source>
        <translation>Zeit auf der ersten Stufe vor dem Sprung, für den Offset.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="192"/>
        <source>Settling window</source>
        <translation>Einschwingfenster</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="193"/>
        <source>Moving-average window of the settling detector.</source>
        <translation>Gleitendes Mittelungsfenster des Einschwingdetektors.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="194"/>
        <source>Settling hold</source>
        <translation>Haltezeit im Band</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="195"/>
        <source>The average must stay in the band this long to count as settled.</source>
        <translation>So lange muss der Mittelwert im Band bleiben, um als eingeschwungen zu gelten.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="196"/>
        <source>Settling band</source>
        <translation>Toleranzband</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="197"/>
        <source>Settling band as a fraction of the step (0.02 = 2%).</source>
        <translation>Toleranzband als Anteil der Sprunghöhe (0.02 = 2%).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="212"/>
        <source>First level (0-150 V).</source>
        <translation>Erste Stufe (0-150 V).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="214"/>
        <source>Last level (0-150 V).</source>
        <translation>Letzte Stufe (0-150 V).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="215"/>
        <source>Increment</source>
        <translation>Schrittweite</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="216"/>
        <source>Step between levels; the paper&apos;s 2.3 mV is one DAC code (a full sweep then has 65536 levels per branch). Use a few volts for a quick look.</source>
        <translation>Abstand zwischen den Stufen; die 2.3 mV des Artikels sind ein DAC-Code (eine vollständige Messung hat dann 65536 Stufen je Ast). Für einen schnellen Überblick einige Volt verwenden.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="218"/>
        <source>Dwell</source>
        <translation>Verweilzeit</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="219"/>
        <source>Time per level; its last half is averaged (the paper gives none).</source>
        <translation>Zeit pro Stufe; ihre zweite Hälfte wird gemittelt (der Artikel nennt keine).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="220"/>
        <source>Direction</source>
        <translation>Richtung</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="222"/>
        <source>updown sweeps up then down, which shows the hysteresis loop.</source>
        <translation>„auf und ab“ fährt erst aufwärts, dann abwärts und zeigt so die Hystereseschleife.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="232"/>
        <source>Sweep run</source>
        <translation>Kennlinienlauf</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="233"/>
        <source>The stored sweep whose fit is inverted; 0: the session&apos;s last completed sweep of the channel, else eq. (2).</source>
        <translation>Die gespeicherte Kennlinienmessung, deren Fit invertiert wird; 0: die letzte abgeschlossene Messung des Kanals in der Sitzung, sonst Gl. (2).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="236"/>
        <source>Slope</source>
        <translation>Steigung</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="237"/>
        <source>Eq. (2)&apos;s slope (1.3); given, it replaces the sweep&apos;s fit.</source>
        <translation>Steigung aus Gl. (2) (1.3); angegeben ersetzt sie den Fit der Kennlinie.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="239"/>
        <source>Intercept</source>
        <translation>Achsenabschnitt</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="240"/>
        <source>Eq. (2)&apos;s intercept (-2634.6); given, it replaces the sweep&apos;s fit.</source>
        <translation>Achsenabschnitt aus Gl. (2) (-2634.6); angegeben ersetzt er den Fit der Kennlinie.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="203"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="243"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="295"/>
        <source>Settle</source>
        <translation>Einschwingen</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="244"/>
        <source>Wait after applying each input (eq. (1) settles in about 322 s).</source>
        <translation>Wartezeit nach dem Anlegen jedes Eingangs (Gl. (1) schwingt in etwa 322 s ein).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="245"/>
        <source>Average</source>
        <translation>Mittelung</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="246"/>
        <source>Then average the output this long.</source>
        <translation>Danach den Ausgang so lange mitteln.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="198"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="247"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="319"/>
        <source>Inverse</source>
        <translation>Inverse</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="172"/>
        <source>Watch for rest</source>
        <translation>Auf Ruhe warten</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="173"/>
        <source>When the readings drift, keep reading up to this long to measure when the stack came to rest (the wait it needed); 0: stop at the warning.</source>
        <translation>Wenn die Messwerte driften, bis zu dieser Dauer weiterlesen, um zu messen, wann der Stapel zur Ruhe kam (die nötige Wartezeit); 0: bei der Warnung aufhören.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="199"/>
        <source>pi: through the PI model of the session&apos;s last up-down sweep, run on the device: from the displacement the sweep&apos;s line gives at From to the one at To; the record&apos;s input is the line&apos;s codes, the plant a compensated loop controls.</source>
        <translation>PI: durch das PI-Modell des letzten Auf-Ab-Sweeps der Sitzung, auf dem Gerät ausgeführt: von der Auslenkung, die die Gerade des Sweeps bei Von ergibt, zu der bei Bis; der Eingang der Aufzeichnung sind die Codes der Geraden, die Strecke, die ein kompensierter Regelkreis regelt.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="204"/>
        <source>pi: the stack moves from rest to From&apos;s displacement first; the record starts this long after.</source>
        <translation>PI: der Stapel fährt zuerst aus der Ruhe zur Auslenkung von Von; die Aufzeichnung beginnt so lange danach.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="248"/>
        <source>poly: the sweep&apos;s polynomial (eq. (7)), applied as DAC codes; pi: the Prandtl-Ishlinskii model of an up-down sweep, run on the device as its exact inverse.</source>
        <translation>Polynom: das Polynom des Sweeps (Gl. (7)), als DAC-Codes angelegt; PI: das Prandtl-Ishlinskii-Modell eines Auf-Ab-Sweeps, vom Gerät als exakte Inverse ausgeführt.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="251"/>
        <source>Approach</source>
        <translation>Anfahrt</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="253"/>
        <source>ascending: each target from the one below it (the paper&apos;s); alternate: from 0 V and from 150 V in turn.</source>
        <translation>aufsteigend: jedes Ziel vom darunterliegenden aus (wie im Paper); abwechselnd: reihum von 0 V und von 150 V.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="255"/>
        <source>Approach hold</source>
        <translation>Anfahrt halten</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="256"/>
        <source>alternate: how long 0 V or 150 V is held before a target.</source>
        <translation>abwechselnd: wie lange 0 V oder 150 V vor einem Ziel gehalten werden.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="263"/>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="264"/>
        <source>Proportional gain (the paper&apos;s 0.25).</source>
        <translation>Proportionalverstärkung (0.25 im Artikel).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="265"/>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="266"/>
        <source>Integral gain (the paper&apos;s 0.005).</source>
        <translation>Integralverstärkung (0.005 im Artikel).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="267"/>
        <source>Kd</source>
        <translation>Kd</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="268"/>
        <source>Derivative gain (the paper&apos;s 1).</source>
        <translation>Differentialverstärkung (1 im Artikel).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="269"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="270"/>
        <source>Derivative filter (the paper: any small filter).</source>
        <translation>Differentialfilter (Artikel: ein beliebiges kleines Filter).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="271"/>
        <source>b</source>
        <translation>b</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="272"/>
        <source>Setpoint weight of the P term, 0..1 (1: the error).</source>
        <translation>Sollwertgewicht des P-Anteils, 0..1 (1: die Regelabweichung).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="273"/>
        <source>c</source>
        <translation>c</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="274"/>
        <source>Setpoint weight of the D term, 0..1 (0: derivative on the measurement, the device&apos;s default; the tuning methods design for 1).</source>
        <translation>Sollwertgewicht des D-Anteils, 0..1 (0: Differenzieren der Messgröße, die Voreinstellung des Geräts; die Einstellverfahren legen für 1 aus).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="276"/>
        <source>Reference</source>
        <translation>Führungsgröße</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="278"/>
        <source>The reference the device&apos;s sequence generator runs.</source>
        <translation>Die Führungsgröße, die der Sequenzgenerator des Geräts erzeugt.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="279"/>
        <source>Setpoint</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="280"/>
        <source>Step target; empty: the present position plus the step size.</source>
        <translation>Sprungziel; leer: die aktuelle Position plus die Sprunghöhe.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="281"/>
        <source>Step size</source>
        <translation>Sprunghöhe</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="282"/>
        <source>The step above the present position when no setpoint is given.</source>
        <translation>Der Sprung über die aktuelle Position, wenn kein Sollwert angegeben ist.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="283"/>
        <source>Amplitude</source>
        <translation>Amplitude</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="284"/>
        <source>Triangle: peak to peak; sine: peak.</source>
        <translation>Dreieck: Spitze-Spitze; Sinus: Spitzenwert.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="285"/>
        <source>Offset</source>
        <translation>Offset</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="286"/>
        <source>Triangle: its minimum; sine: its centre; empty: the present position.</source>
        <translation>Dreieck: sein Minimum; Sinus: seine Mitte; leer: die aktuelle Position.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="289"/>
        <source>Triangle and sine period.</source>
        <translation>Periode von Dreieck und Sinus.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="290"/>
        <source>Cycles</source>
        <translation>Zyklen</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="291"/>
        <source>Triangle and sine cycles.</source>
        <translation>Anzahl der Zyklen von Dreieck und Sinus.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="293"/>
        <source>The loop closes at rest here (0: at 0 V): an undershoot needs room below the start.</source>
        <translation>Der Regelkreis schließt hier in Ruhe (0: bei 0 V): ein Unterschwingen braucht Platz unter dem Start.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="296"/>
        <source>From above 0 V: held this long in open loop first.</source>
        <translation>Ab über 0 V: zuerst so lange im offenen Kreis gehalten.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="298"/>
        <source>The loop holds the present position this long first.</source>
        <translation>Der Regelkreis hält zuerst so lange die aktuelle Position.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="299"/>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="300"/>
        <source>Record after the step (the paper&apos;s loop settles in about 517 s).</source>
        <translation>Aufzeichnung nach dem Sprung (der Regelkreis des Artikels schwingt in etwa 517 s ein).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="302"/>
        <source>One record every sample time.</source>
        <translation>Eine Aufzeichnung pro Abtastzeit.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="307"/>
        <source>Setpoint filter</source>
        <translation>Sollwertfilter</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="312"/>
        <source>Feedforward filter</source>
        <translation>Vorsteuerfilter</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="316"/>
        <source>Impulses</source>
        <translation>Impulse</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="317"/>
        <source>The 2dof design&apos;s impulse shaper as T:A,T:A,... (seconds and amplitudes summing to 1); empty: the setpoint unshaped.</source>
        <translation>Impulsformer des 2dof-Entwurfs als T:A,T:A,... (Sekunden und Amplituden mit Summe 1); leer: Sollwert ungeformt.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="320"/>
        <source>pi: the PI model of the session&apos;s last up-down sweep runs on the device as feedforward (PID + PI inverse); the model should then be identified through it (a step test with inverse pi).</source>
        <translation>PI: das PI-Modell des letzten Auf-Ab-Sweeps der Sitzung läuft auf dem Gerät als Vorsteuerung (PID + PI-Inverse); das Modell sollte dann durch sie identifiziert sein (ein Sprungversuch mit Inverse PI).</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="390"/>
        <source>Margin</source>
        <translation>Spielraum</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="391"/>
        <source>A structure with more parameters is recommended only if its fit is this many points better.</source>
        <translation>Eine Struktur mit mehr Parametern wird nur empfohlen, wenn ihr Fit um so viele Punkte besser ist.</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="394"/>
        <source>Initialization, then a step test, then TABLE I and the recommended model (paper, section III).</source>
        <translation>Initialisierung, dann ein Sprungversuch, dann TABELLE I und das empfohlene Modell (Artikel, Abschnitt III).</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="36"/>
        <source>sweep run %1 ran one way; a hysteresis model needs direction updown</source>
        <translation>Sweep-Lauf %1 lief nur in eine Richtung; ein Hysteresemodell braucht direction updown</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="39"/>
        <source>sweep run %1 has more than 2000 levels and stored no points</source>
        <translation>Sweep-Lauf %1 hat mehr als 2000 Stufen und speicherte keine Punkte</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="49"/>
        <source>sweep run %1 has %2 levels (both branches); a %3-operator hysteresis model needs at least %4: run the sweep again with a smaller increment, for example %5 V over %6..%7 V</source>
        <translation>Sweep-Lauf %1 hat %2 Stufen (beide Äste); ein Hysteresemodell mit %3 Operatoren braucht mindestens %4: wiederholen Sie den Sweep mit kleinerer Schrittweite, zum Beispiel %5 V über %6..%7 V</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="72"/>
        <source>sweep run %1: hysteresis fit: %2</source>
        <translation>Sweep-Lauf %1: Hysterese-Fit: %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="97"/>
        <source>%1: a reference path needs both %2 and %3 (as piezoctl tune --method 2dof writes them)</source>
        <translation>%1: Ein Referenzpfad braucht %2 und %3 (wie piezoctl tune --method 2dof sie ausgibt)</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="104"/>
        <location filename="../core/experiment/parameter_reader.cpp" line="109"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="97"/>
        <source>sweep-run: there is no run %1 in the session</source>
        <translation>sweep-run: In der Sitzung gibt es keinen Lauf %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="102"/>
        <source>sweep-run: run %1 is not a completed sweep with a fit</source>
        <translation>sweep-run: Lauf %1 ist keine abgeschlossene Kennlinienmessung mit Fit</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="141"/>
        <source>inverse: pi: %1 fitted no rising line; a design through the inverse needs its slope</source>
        <translation>inverse: pi: %1 ergab keine steigende Gerade; ein Entwurf durch die Inverse braucht ihre Steigung</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="168"/>
        <source>there is no run %1 in the session</source>
        <translation>In der Sitzung gibt es keinen Lauf %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="174"/>
        <source>run %1 is a %2 run (%3), not a completed step test or identification run</source>
        <translation>Lauf %1 ist ein %2-Lauf (%3), kein abgeschlossener Sprungversuch oder Identifikationslauf</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="188"/>
        <source>run %1 has %2 samples on channel %3; a step test needs at least 10</source>
        <translation>Lauf %1 hat %2 Abtastwerte auf Kanal %3; ein Sprungversuch braucht mindestens 10</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="202"/>
        <source>run %1, sample %2 (t = %3 s): no %4; identification works in DAC codes and sensor counts</source>
        <translation>Lauf %1, Abtastwert %2 (t = %3 s): kein %4; die Identifikation arbeitet in DAC-Codes und Sensor-Counts</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="207"/>
        <source>DAC code</source>
        <translation>DAC-Code</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="207"/>
        <source>sensor counts</source>
        <translation>Sensor-Counts</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="229"/>
        <source>run %1, sample %2: time %3 s is not after the previous sample&apos;s</source>
        <translation>Lauf %1, Abtastwert %2: Die Zeit %3 s liegt nicht nach der des vorigen Abtastwerts</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="238"/>
        <source>run %1, sample %2: step %3 s differs from the sample time %4 s by more than 1% (uneven sampling)</source>
        <translation>Lauf %1, Abtastwert %2: Der Schritt %3 s weicht um mehr als 1% von der Abtastzeit %4 s ab (ungleichmäßige Abtastung)</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="247"/>
        <source>%1 run %2, channel %3</source>
        <translation>%1-Lauf %2, Kanal %3</translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="75"/>
        <source>unknown experiment &apos;%1&apos; (%2)</source>
        <translation>Unbekanntes Experiment „%1“ (%2)</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="46"/>
        <source>zero %1 nm, std %2 nm</source>
        <translation>Null %1 nm, Std.-Abw. %2 nm</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="50"/>
        <source>%1; NOT AT REST: drifting %2 nm/s (%3 nm over %4 s)</source>
        <translation>%1; NICHT IN RUHE: Drift %2 nm/s (%3 nm über %4 s)</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="54"/>
        <source>%1: at rest %2 s after the readings began; initialize again after that wait</source>
        <translation>%1: in Ruhe %2 s nach Beginn der Messung; nach dieser Wartezeit erneut initialisieren</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="57"/>
        <source>%1: still %2 nm/s at the end of the watch; wait longer and initialize again</source>
        <translation>%1: am Ende der Beobachtung noch %2 nm/s; länger warten und erneut initialisieren</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="59"/>
        <source>%1: initialize again when the stack has settled</source>
        <translation>%1: erneut initialisieren, wenn der Stapel zur Ruhe gekommen ist</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="76"/>
        <source>slope %1, hysteresis %2%</source>
        <translation>Steigung %1, Hysterese %2%</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="110"/>
        <source>inverse: pi: %1 fitted a degree-%2 polynomial; the step needs its line</source>
        <translation>inverse: pi: %1 passte ein Polynom vom Grad %2 an; der Sprung braucht seine Gerade</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="127"/>
        <source>imported, %1 samples</source>
        <translation>importiert, %1 Abtastwerte</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="128"/>
        <source>gain %1 counts/code, settling %2 s</source>
        <translation>Verstärkung %1 Counts/Code, Einschwingzeit %2 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="181"/>
        <source>worst error %1% of range</source>
        <translation>größter Fehler %1% des Bereichs</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="204"/>
        <source>Inverse: the fit of sweep run %1.</source>
        <translation>Umkehrung: der Fit des Kennlinienlaufs %1.</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="212"/>
        <source>Inverse: the Prandtl-Ishlinskii model of %1, run on the device as its exact inverse; targets become positions.</source>
        <translation>Inverse: das Prandtl-Ishlinskii-Modell von %1, vom Gerät als exakte Inverse ausgeführt; Ziele werden Positionen.</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="215"/>
        <source>Inverse: the PI model needs an up-down sweep of this channel.</source>
        <translation>Inverse: Das PI-Modell braucht einen Auf-Ab-Sweep dieses Kanals.</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="217"/>
        <source>Inverse: the line of slope and intercept given here.</source>
        <translation>Umkehrung: die Gerade mit der hier angegebenen Steigung und dem Achsenabschnitt.</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="219"/>
        <source>Inverse: the fit of %1, the session&apos;s last sweep of this channel.</source>
        <translation>Umkehrung: der Fit von %1, der letzten Kennlinienmessung dieses Kanals in der Sitzung.</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="225"/>
        <source>Inverse: eq. (2) (no completed sweep of this channel in the session).</source>
        <translation>Umkehrung: Gl. (2) (keine abgeschlossene Kennlinienmessung dieses Kanals in der Sitzung).</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="257"/>
        <source>not settled within the run</source>
        <translation>innerhalb des Laufs nicht eingeschwungen</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="259"/>
        <source>settling %1 s (predicted %2 s)</source>
        <translation>Einschwingzeit %1 s (vorhergesagt %2 s)</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="265"/>
        <source>tracking RMS %1%</source>
        <translation>Folgefehler RMS %1%</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="324"/>
        <source>no stable model</source>
        <translation>kein stabiles Modell</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="325"/>
        <source>recommends %1p%2z%3, fit %4%, R² %5%</source>
        <translation>empfiehlt %1p%2z%3, Fit %4%, R² %5%</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="393"/>
        <source>partial: %1 samples</source>
        <translation>unvollständig: %1 Abtastwerte</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="260"/>
        <source>inverse: pi takes its model from a sweep; slope and intercept are for poly</source>
        <translation>inverse: pi nimmt sein Modell aus einem Sweep; Steigung und Achsenabschnitt gelten für poly</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="115"/>
        <source>inverse: pi needs an up-down sweep of channel %1 in the session (run sweep with direction updown)</source>
        <translation>inverse: pi braucht einen Auf-Ab-Sweep von Kanal %1 in der Sitzung (Sweep mit direction updown ausführen)</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="122"/>
        <source>inverse: pi: %1</source>
        <translation>inverse: pi: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="125"/>
        <source>%1, PI model (%2 operators, fit %3 counts RMS)</source>
        <translation>%1, PI-Modell (%2 Operatoren, Fit %3 Counts RMS)</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::ClosedLoopExperiment</name>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="193"/>
        <source>the reference spans %1..%2 nm, beyond the stroke 0..%3 nm (0..150 V at %4 counts per code, %5 nm per count)</source>
        <translation>Die Führungsgröße überstreicht %1..%2 nm, mehr als der Hub 0..%3 nm (0..150 V bei %4 Counts je Code, %5 nm je Count)</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="205"/>
        <source>from must be 0..150 V, not %1</source>
        <translation>from muss 0..150 V sein, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="207"/>
        <source>settle must be 0..1e4 s, not %1</source>
        <translation>settle muss 0..1e4 s sein, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="214"/>
        <source>PID gains refused: %1</source>
        <translation>PID-Verstärkungen abgelehnt: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="216"/>
        <source>b and c (the setpoint weights) must lie in 0..1, not %1 and %2</source>
        <translation>b und c (die Sollwertgewichte) müssen in 0..1 liegen, nicht %1 und %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="220"/>
        <source>reference must be step, triangle or sine, not &apos;%1&apos;</source>
        <translation>reference muss step (Sprung), triangle (Dreieck) oder sine (Sinus) sein, nicht „%1“</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="227"/>
        <source>duration must be 10 samples to 1e5 s, not %1</source>
        <translation>duration muss zwischen 10 Abtastperioden und 1e5 s liegen, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="229"/>
        <source>setpoint must be a number of nm</source>
        <translation>setpoint muss eine Zahl in nm sein</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="235"/>
        <source>amplitude must be &gt; 0 nm, not %1</source>
        <translation>amplitude muss &gt; 0 nm sein, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="237"/>
        <source>period must be 10 samples to 1e5 s, not %1</source>
        <translation>period muss zwischen 10 Abtastperioden und 1e5 s liegen, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="239"/>
        <source>cycles must be 1..1000, not %1</source>
        <translation>cycles muss 1..1000 betragen, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="241"/>
        <source>offset must be a number of nm</source>
        <translation>offset muss eine Zahl in nm sein</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="244"/>
        <source>the prediction model (%1) is not a stable transfer function</source>
        <translation>Das Vorhersagemodell (%1) ist keine stabile Übertragungsfunktion</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="247"/>
        <source>the prediction model&apos;s DC gain must be &gt; 0 counts per code, not %1</source>
        <translation>Die Gleichverstärkung des Vorhersagemodells muss &gt; 0 Counts je Code sein, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="250"/>
        <source>the nominal calibration must be &gt; 0 nm per count</source>
        <translation>Die Nennkalibrierung muss &gt; 0 nm je Count sein</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="265"/>
        <source>%1: a feedforward filter or impulses need a setpoint filter (the reference path of piezoctl tune --method 2dof has all three)</source>
        <translation>%1: Ein Vorsteuerfilter oder Impulse brauchen ein Sollwertfilter (der Referenzpfad von piezoctl tune --method 2dof hat alle drei)</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="271"/>
        <source>%1: the reference path runs with the step reference, not %2</source>
        <translation>%1: Der Referenzpfad läuft mit der Sprung-Führungsgröße, nicht mit %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="286"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="299"/>
        <source>sending the hysteresis model</source>
        <translation>Senden des Hysteresemodells</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="310"/>
        <source>moving to %1 V</source>
        <translation>Fahren auf %1 V</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="320"/>
        <source>reading the sequence&apos;s state</source>
        <translation>Lesen des Sequenzzustands</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="323"/>
        <source>at rest at %1 V: %2 %</source>
        <translation>in Ruhe bei %1 V: %2 %</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="327"/>
        <source>the move to %1 V was aborted on the device</source>
        <translation>die Fahrt auf %1 V wurde auf dem Gerät abgebrochen</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="340"/>
        <source>reading the channel&apos;s position and calibration</source>
        <translation>Position und Kalibrierung des Kanals werden gelesen</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="369"/>
        <source>starting the reference</source>
        <translation>Führungsgröße wird gestartet</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="392"/>
        <source>switching the hysteresis inverse off</source>
        <translation>Ausschalten der Hysterese-Inversen</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="397"/>
        <source>setting the inverse&apos;s feedforward form</source>
        <translation>Vorsteuerungsform der Inversen setzen</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="399"/>
        <source>switching the hysteresis inverse on</source>
        <translation>Einschalten der Hysterese-Inversen</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="407"/>
        <source>switching the reference path off</source>
        <translation>Ausschalten des Referenzpfads</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="409"/>
        <source>sending the reference path</source>
        <translation>Senden des Referenzpfads</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="412"/>
        <source>switching the reference path on</source>
        <translation>Einschalten des Referenzpfads</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="415"/>
        <source>setting the PID gains</source>
        <translation>PID-Verstärkungen werden gesetzt</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="380"/>
        <source>configuring the recorder</source>
        <translation>Rekorder wird konfiguriert</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="222"/>
        <source>sample must be 0.001..10 s, not %1</source>
        <translation>sample: Die Abtastperiode muss 0.001..10 s betragen, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="225"/>
        <source>pre-step must be 0..1e4 s, not %1</source>
        <translation>pre-step: Die Zeit vor dem Sprung muss 0..1e4 s betragen, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="231"/>
        <source>step-size must be a non-zero number of nm, not %1</source>
        <translation>step-size: Der Sprung muss eine von null verschiedene Zahl in nm sein, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="384"/>
        <source>closing the loop</source>
        <translation>Regelkreis wird geschlossen</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="425"/>
        <source>switching the reference path off failed: %1</source>
        <translation>Ausschalten des Referenzpfads fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="431"/>
        <source>switching the hysteresis inverse off failed: %1</source>
        <translation>Ausschalten der Hysterese-Inversen fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="443"/>
        <source>the device opened the loop at t = %1 s (emergency stop or watchdog)</source>
        <translation>Das Gerät hat den Regelkreis bei t = %1 s geöffnet (Not-Aus oder Watchdog)</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="451"/>
        <source>closed loop: %1 s of %2 s</source>
        <translation>Geschlossener Regelkreis: %1 s von %2 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="467"/>
        <source>only %1 records arrived</source>
        <translation>Nur %1 Aufzeichnungen sind angekommen</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="529"/>
        <source>the prediction failed: %1</source>
        <translation>Die Vorhersage ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="633"/>
        <source>the PID trial is not stored: %1</source>
        <translation>Der PID-Versuch wurde nicht gespeichert: %1</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::Experiment</name>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="36"/>
        <source>lost the link to %1 during the run (the device ramps its outputs to 0 V)</source>
        <translation>Verbindung zu %1 während des Laufs verloren (das Gerät fährt seine Ausgänge auf 0 V)</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="56"/>
        <source>channel must be 1..%1, not %2</source>
        <translation>Der Kanal muss 1..%1 sein, nicht %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="77"/>
        <source>not connected to a device</source>
        <translation>Nicht mit einem Gerät verbunden</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="91"/>
        <source>the run is not stored: %1</source>
        <translation>Der Lauf wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="116"/>
        <source>taking control of the device</source>
        <translation>Steuerung des Geräts wird übernommen</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="118"/>
        <source>bringing channel %1 to 0 V</source>
        <translation>Kanal %1 wird auf 0 V gebracht</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="119"/>
        <source>reading the servo rate</source>
        <translation>Servorate wird gelesen</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="132"/>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="142"/>
        <source>%1 failed: %2</source>
        <translation>%1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="153"/>
        <source>recorder: %1</source>
        <translation>Rekorder: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="155"/>
        <source>the device lost %1 records (the host read too slowly)</source>
        <translation>Das Gerät hat %1 Aufzeichnungen verloren (der Rechner hat zu langsam gelesen)</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="228"/>
        <source>making channel %1 safe failed: %2</source>
        <translation>Kanal %1 konnte nicht in den sicheren Zustand gebracht werden: %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="24"/>
        <source>the hysteresis model cannot run on the device: %1</source>
        <translation>Das Hysteresemodell kann nicht auf dem Gerät laufen: %1</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::IdentifyExperiment</name>
    <message>
        <location filename="../core/experiment/identify.cpp" line="69"/>
        <source>identification: fitting %1 structures</source>
        <translation>Identifikation: %1 Strukturen werden angepasst</translation>
    </message>
    <message>
        <location filename="../core/experiment/identify.cpp" line="92"/>
        <source>identification: %1</source>
        <translation>Identifikation: %1</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::InitExperiment</name>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="30"/>
        <source>samples must be 2..100000, not %1</source>
        <translation>samples muss 2..100000 betragen, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="32"/>
        <source>period must be 0.001..60 s, not %1</source>
        <translation>period muss 0.001..60 s betragen, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="34"/>
        <source>drift-warn must be &gt;= 0 nm, not %1</source>
        <translation>drift-warn: Die Schwelle der Driftwarnung muss &gt;= 0 nm sein, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="36"/>
        <source>rest-watch must be 0..3600 s, not %1</source>
        <translation>rest-watch: Das Warten auf Ruhe muss 0..3600 s sein, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="48"/>
        <source>configuring the recorder</source>
        <translation>Rekorder wird konfiguriert</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="49"/>
        <source>reading the device time</source>
        <translation>Gerätezeit wird gelesen</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="89"/>
        <source>initialization: %1/%2 samples</source>
        <translation>Initialisierung: %1/%2 Abtastwerte</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="102"/>
        <source>initialization: not at rest; watching the drift (%1 s of %2 s)</source>
        <translation>Initialisierung: nicht in Ruhe; Drift wird beobachtet (%1 s von %2 s)</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="114"/>
        <source>the stack came to rest %1 s after the readings began (zero then %2 nm): wait that long after a move before initializing</source>
        <translation>der Stapel kam %1 s nach Beginn der Messung zur Ruhe (Nullpunkt dann %2 nm): nach einer Bewegung so lange vor dem Initialisieren warten</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="122"/>
        <source>still drifting %1 nm/s %2 s after the readings began: wait longer than that before initializing</source>
        <translation>driftet %2 s nach Beginn der Messung noch mit %1 nm/s: vor dem Initialisieren länger warten</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="134"/>
        <source>drift of %1 nm over %2 s exceeds %3 nm: the stack was not at rest</source>
        <translation>Drift von %1 nm über %2 s übersteigt %3 nm: Der Aktor war nicht in Ruhe</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::Reader</name>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="23"/>
        <source>&apos;%1&apos; is not a parameter of %2 (%3)</source>
        <translation>„%1“ ist kein Parameter von %2 (%3)</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="45"/>
        <source>%1 must be a number, not &apos;%2&apos;</source>
        <translation>%1 muss eine Zahl sein, nicht „%2“</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="66"/>
        <source>%1 must be a whole number, not &apos;%2&apos;</source>
        <translation>%1 muss eine ganze Zahl sein, nicht „%2“</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="79"/>
        <source>%1: &apos;%2&apos; is not a number</source>
        <translation>%1: „%2“ ist keine Zahl</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::StepExperiment</name>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="178"/>
        <source>%1 must be 0..150 V, not %2</source>
        <translation>%1 muss 0..150 V betragen, nicht %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="180"/>
        <source>the step from %1 V to %2 V is smaller than one DAC code (2.29 mV)</source>
        <translation>Der Sprung von %1 V auf %2 V ist kleiner als ein DAC-Code (2.29 mV)</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="187"/>
        <source>max-duration must be more than the pre-step time (%1 s) and at most 1e5 s, not %2</source>
        <translation>max-duration muss größer als die Zeit vor dem Sprung (%1 s) und höchstens 1e5 s sein, nicht %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="183"/>
        <source>sample must be 0.001..10 s, not %1</source>
        <translation>sample: Die Abtastperiode muss 0.001..10 s betragen, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="185"/>
        <source>pre-step must be 0..1000 s, not %1</source>
        <translation>pre-step: Die Zeit vor dem Sprung muss 0..1000 s betragen, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="192"/>
        <source>window (the settling window) must be at least one sample</source>
        <translation>window: Das Einschwingfenster muss mindestens einen Abtastwert umfassen</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="194"/>
        <source>hold (the settling hold) must be &gt;= 0 s</source>
        <translation>hold: Die Haltezeit im Band muss &gt;= 0 s sein</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="196"/>
        <source>band (the settling band) must be in (0, 1)</source>
        <translation>band: Das Toleranzband muss in (0, 1) liegen</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="201"/>
        <source>the sweep&apos;s line must rise (slope &gt; 0 counts per code)</source>
        <translation>die Gerade des Sweeps muss steigen (Steigung &gt; 0 Counts pro Code)</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="203"/>
        <source>settle must be 0..1e4 s, not %1</source>
        <translation>settle muss 0..1e4 s sein, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="218"/>
        <source>sending the hysteresis model</source>
        <translation>Senden des Hysteresemodells</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="221"/>
        <source>switching the hysteresis inverse on</source>
        <translation>Einschalten der Hysterese-Inversen</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="225"/>
        <source>reading the calibration</source>
        <translation>Lesen der Kalibrierung</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="230"/>
        <source>positioning at %1 nm</source>
        <translation>Positionieren auf %1 nm</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="251"/>
        <source>switching the hysteresis inverse off failed: %1</source>
        <translation>Ausschalten der Hysterese-Inversen fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="261"/>
        <source>configuring the recorder</source>
        <translation>Rekorder wird konfiguriert</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="267"/>
        <source>starting the step sequence</source>
        <translation>Sprungsequenz wird gestartet</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="293"/>
        <source>step test: %1 s of at most %2 s</source>
        <translation>Sprungversuch: %1 s von höchstens %2 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="298"/>
        <source>no steady state within %1 s; the record ends there</source>
        <translation>Kein stationärer Zustand innerhalb von %1 s; die Aufzeichnung endet dort</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::SweepExperiment</name>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="54"/>
        <source>from must be 0..150 V, not %1</source>
        <translation>from muss 0..150 V betragen, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="56"/>
        <source>to must be 0..150 V, not %1</source>
        <translation>to muss 0..150 V betragen, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="58"/>
        <source>to (%1 V) must be above from (%2 V)</source>
        <translation>to (%1 V) muss über from (%2 V) liegen</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="62"/>
        <source>increment must be at least one DAC code (0.0023 V), not %1</source>
        <translation>increment muss mindestens ein DAC-Code (0.0023 V) sein, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="65"/>
        <source>increment (%1 V) must not exceed the range (%2 V)</source>
        <translation>increment (%1 V) darf den Bereich (%2 V) nicht überschreiten</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="68"/>
        <source>dwell must be more than 0 and at most 1e4 s, not %1</source>
        <translation>dwell muss größer als 0 und höchstens 1e4 s sein, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="70"/>
        <source>averaging fraction must be in (0, 1], not %1</source>
        <translation>Der Mittelungsanteil muss in (0, 1] liegen, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="74"/>
        <source>direction must be up, down or updown, not &apos;%1&apos;</source>
        <translation>direction muss up (aufwärts), down (abwärts) oder updown (auf und ab) sein, nicht „%1“</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="76"/>
        <source>fit degree must be 1..5, not %1</source>
        <translation>Der Grad des Fits muss 1..5 sein, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="95"/>
        <source>configuring the recorder</source>
        <translation>Rekorder wird konfiguriert</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="98"/>
        <source>starting the staircase</source>
        <translation>Treppe wird gestartet</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="114"/>
        <source>reading the staircase&apos;s state</source>
        <translation>Zustand der Treppe wird gelesen</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="117"/>
        <source>sweep: %1 levels of %2</source>
        <translation>Kennlinie: %1 von %2 Stufen</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="119"/>
        <source>the staircase was aborted on the device</source>
        <translation>Die Treppe wurde auf dem Gerät abgebrochen</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="177"/>
        <source>only %1 levels were recorded, too few for the fit</source>
        <translation>Nur %1 Stufen wurden aufgezeichnet, zu wenige für den Fit</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="186"/>
        <source>steady-state fit: %1</source>
        <translation>Stationärer Fit: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="212"/>
        <source>%1 levels recorded of %2 expected</source>
        <translation>%1 von %2 erwarteten Stufen aufgezeichnet</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::VerifyExperiment</name>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="245"/>
        <source>settle must be 0..1e4 s</source>
        <translation>settle muss 0..1e4 s betragen</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="247"/>
        <source>average must be in (0, 1e4] s</source>
        <translation>average muss in (0, 1e4] s liegen</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="249"/>
        <source>the output range must be &gt; 0 counts</source>
        <translation>Der Ausgangsbereich muss &gt; 0 Counts sein</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="266"/>
        <source>the static map cannot be inverted: %1</source>
        <translation>Die statische Kennlinie kann nicht invertiert werden: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="243"/>
        <source>targets: at least one is needed</source>
        <translation>targets: Mindestens ein Ziel ist nötig</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="251"/>
        <source>approach-hold must be 0..1e4 s</source>
        <translation>approach-hold: Die Anfahrt-Haltezeit muss 0..1e4 s sein</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="257"/>
        <source>targets: %1 is not a number</source>
        <translation>targets: Ziel %1 ist keine Zahl</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="261"/>
        <source>slope must be &gt; 0 counts per code</source>
        <translation>slope: Die statische Steigung muss &gt; 0 Counts je Code sein</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="263"/>
        <source>intercept must be finite</source>
        <translation>intercept: Der statische Achsenabschnitt muss endlich sein</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="269"/>
        <source>targets: %1 counts is outside the reachable range %2..%3 counts</source>
        <translation>targets: Das Ziel %1 Counts liegt außerhalb des erreichbaren Bereichs %2..%3 Counts</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="297"/>
        <source>sending the hysteresis model</source>
        <translation>Senden des Hysteresemodells</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="299"/>
        <source>switching the hysteresis inverse on</source>
        <translation>Einschalten der Hysterese-Inversen</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="301"/>
        <source>reading the calibration</source>
        <translation>Lesen der Kalibrierung</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="314"/>
        <source>configuring the recorder</source>
        <translation>Rekorder wird konfiguriert</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="316"/>
        <source>reading the device time</source>
        <translation>Gerätezeit wird gelesen</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="338"/>
        <source>approaching from %1 V</source>
        <translation>Anfahrt von %1 V</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="351"/>
        <source>positioning at %1 nm</source>
        <translation>Positionieren auf %1 nm</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="356"/>
        <source>applying DAC code %1</source>
        <translation>DAC-Code %1 wird angelegt</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="391"/>
        <source>verification: target %1 of %2</source>
        <translation>Verifikation: Ziel %1 von %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="442"/>
        <source>switching the hysteresis inverse off</source>
        <translation>Ausschalten der Hysterese-Inversen</translation>
    </message>
</context>
<context>
    <name>piezo::ident::ModelTable</name>
    <message>
        <location filename="../core/ident/model_table.cpp" line="181"/>
        <source>%1 models whose estimated initial state leaves the record (it cancels the level) were not considered.</source>
        <translation>%1 Modelle, deren geschätzter Anfangszustand den Datensatz verlässt (er hebt den Pegel auf), wurden nicht berücksichtigt.</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="185"/>
        <source>1 model whose estimated initial state leaves the record (it cancels the level) was not considered.</source>
        <translation>1 Modell, dessen geschätzter Anfangszustand den Datensatz verlässt (er hebt den Pegel auf), wurde nicht berücksichtigt.</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="197"/>
        <source>No identified model is stable, so none is recommended.</source>
        <translation>Kein identifiziertes Modell ist stabil, daher wird keines empfohlen.</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="199"/>
        <source>No stable model has its initial state inside the record, so none is recommended.</source>
        <translation>Kein stabiles Modell hat seinen Anfangszustand innerhalb des Datensatzes, daher wird keines empfohlen.</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="234"/>
        <source>%1 has the best fit on the validation data (%2%) and no simpler stable model comes within %3 points of it.</source>
        <translation>%1 hat auf den Validierungsdaten den besten Fit (%2%), und kein einfacheres stabiles Modell kommt ihm auf %3 Punkte nahe.</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="236"/>
        <source>%1 has the best fit (%2%) and no simpler stable model comes within %3 points of it.</source>
        <translation>%1 hat den besten Fit (%2%), und kein einfacheres stabiles Modell kommt ihm auf %3 Punkte nahe.</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="241"/>
        <source>%1 fits the validation data %2%, within %3 points of the best, %4 (%5%), with %6 parameters instead of %7.</source>
        <translation>%1 passt auf die Validierungsdaten zu %2%, innerhalb von %3 Punkten des besten, %4 (%5%), mit %6 statt %7 Parametern.</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="243"/>
        <source>%1 fits %2%, within %3 points of the best, %4 (%5%), with %6 parameters instead of %7.</source>
        <translation>%1 passt zu %2%, innerhalb von %3 Punkten des besten, %4 (%5%), mit %6 statt %7 Parametern.</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="250"/>
        <source>It is non-minimum-phase (a right-half-plane zero): expect an initial undershoot and keep the loop gain moderate.</source>
        <translation>Es ist nicht minimalphasig (eine Nullstelle in der rechten Halbebene): anfängliches Unterschwingen ist zu erwarten, die Kreisverstärkung maßvoll halten.</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="257"/>
        <source>%1 unstable models were not considered.</source>
        <translation>%1 instabile Modelle wurden nicht berücksichtigt.</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="259"/>
        <source>%1 unstable model was not considered.</source>
        <translation>%1 instabiles Modell wurde nicht berücksichtigt.</translation>
    </message>
</context>
<context>
    <name>piezo::link</name>
    <message>
        <location filename="../core/link/link_budget.cpp" line="26"/>
        <source>serial %1 baud 8N1 (%2 bytes/s)</source>
        <translation>seriell %1 Baud 8N1 (%2 Byte/s)</translation>
    </message>
    <message>
        <location filename="../core/link/link_budget.cpp" line="39"/>
        <source>%1 records/s per channel: the link is not rate-limited</source>
        <translation>%1 Aufzeichnungen/s je Kanal: Die Verbindung ist nicht ratenbegrenzt</translation>
    </message>
    <message>
        <location filename="../core/link/link_budget.cpp" line="77"/>
        <source>the requested %1 records/s per channel fit</source>
        <translation>Die angeforderten %1 Aufzeichnungen/s je Kanal passen</translation>
    </message>
    <message>
        <location filename="../core/link/link_budget.cpp" line="80"/>
        <source>%1 channel(s) at %2 records/s would need %3 bytes/s, %4% of the line</source>
        <translation>%1 Kanal/Kanäle mit %2 Aufzeichnungen/s bräuchten %3 Byte/s, %4% der Leitung</translation>
    </message>
    <message>
        <location filename="../core/link/link_budget.cpp" line="85"/>
        <source>%1: %2 records/s per channel (one every %3 ticks) on %4 of %5 channel(s), %6 bytes/s = %7% of the line (budget %8%), pulls of at most %9 records every %10 ms; %11</source>
        <translation>%1: %2 Aufzeichnungen/s je Kanal (eine alle %3 Takte) auf %4 von %5 Kanal/Kanälen, %6 Byte/s = %7% der Leitung (Budget %8%), Abrufe von höchstens %9 Aufzeichnungen alle %10 ms; %11</translation>
    </message>
    <message>
        <location filename="../core/link/link_budget.cpp" line="88"/>
        <source>rate-limited link</source>
        <translation>ratenbegrenzte Verbindung</translation>
    </message>
</context>
<context>
    <name>piezo::link::IoDeviceLink</name>
    <message>
        <location filename="../core/link/io_device_link.cpp" line="18"/>
        <source>closed</source>
        <translation>geschlossen</translation>
    </message>
</context>
<context>
    <name>piezo::link::SerialLink</name>
    <message>
        <location filename="../core/link/serial_link.cpp" line="36"/>
        <source>cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
</context>
<context>
    <name>piezo::link::SimLink</name>
    <message>
        <location filename="../core/link/sim_link.cpp" line="40"/>
        <source>embedded controller: %1</source>
        <translation>Eingebetteter Controller: %1</translation>
    </message>
    <message>
        <location filename="../core/link/sim_link.cpp" line="70"/>
        <source>closed</source>
        <translation>geschlossen</translation>
    </message>
</context>
<context>
    <name>piezo::link::TcpLink</name>
    <message>
        <location filename="../core/link/tcp_link.cpp" line="14"/>
        <source>no answer from %1 within %2 ms</source>
        <translation>Keine Antwort von %1 innerhalb von %2 ms</translation>
    </message>
    <message>
        <location filename="../core/link/tcp_link.cpp" line="34"/>
        <source>the controller closed the connection</source>
        <translation>Der Controller hat die Verbindung geschlossen</translation>
    </message>
</context>
<context>
    <name>piezo::session</name>
    <message>
        <location filename="../core/session/servo_design.cpp" line="97"/>
        <source>Trial</source>
        <translation>Versuch</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="97"/>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="97"/>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="97"/>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="97"/>
        <source>Kd</source>
        <translation>Kd</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="98"/>
        <source>Settling pred.</source>
        <translation>Einschwingzeit (vorh.)</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="98"/>
        <source>Settling meas.</source>
        <translation>Einschwingzeit (gem.)</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="104"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="108"/>
        <source>step run %1</source>
        <translation>Sprunglauf %1</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="108"/>
        <source>applied</source>
        <translation>angewandt</translation>
    </message>
</context>
<context>
    <name>piezo::session::AppSession</name>
    <message>
        <location filename="../core/session/app_session.cpp" line="30"/>
        <source>coarse axis %1 (%2)</source>
        <translation>Grobachse %1 (%2)</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="76"/>
        <source>connecting to %1</source>
        <translation>Verbinde mit %1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="103"/>
        <source>%1: the link was lost during the run of %2 steps (the controller&apos;s watchdog stops it)</source>
        <translation>%1: Die Verbindung ging während des Laufs von %2 Schritten verloren (der Watchdog des Controllers hält ihn an)</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="111"/>
        <source>link to %1 lost: reconnecting (the device&apos;s watchdog ramps its outputs to 0 V)</source>
        <translation>Verbindung zu %1 verloren: Neuverbindung läuft (der Watchdog des Geräts fährt seine Ausgänge auf 0 V)</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="115"/>
        <source>disconnected</source>
        <translation>getrennt</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="117"/>
        <source>connected: %1</source>
        <translation>verbunden: %1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="124"/>
        <source>at connection</source>
        <translation>beim Verbinden</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="140"/>
        <source>read-only: another host holds control of the controller</source>
        <translation>Nur lesen: Ein anderer Rechner hat die Steuerung des Controllers</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="152"/>
        <source>not connected: %1 V not sent</source>
        <translation>Nicht verbunden: %1 V nicht gesendet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="154"/>
        <location filename="../core/session/app_session.cpp" line="845"/>
        <location filename="../core/session/app_session.cpp" line="867"/>
        <source>channel %1 is running an experiment: cancel it first</source>
        <translation>Auf Kanal %1 läuft ein Experiment: zuerst abbrechen</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="159"/>
        <source>channel %1 set to %2 V</source>
        <translation>Kanal %1 auf %2 V gesetzt</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="161"/>
        <source>channel %1: %2 V refused: %3</source>
        <translation>Kanal %1: %2 V abgelehnt: %3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="172"/>
        <source>EMERGENCY STOP: every output ramped to 0 V</source>
        <translation>NOT-AUS: alle Ausgänge auf 0 V gefahren</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="173"/>
        <source>emergency stop failed: %1</source>
        <translation>Not-Aus fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="252"/>
        <source>channel %1: the recorder lost %2 records (a gap in the trace)</source>
        <translation>Kanal %1: Der Rekorder hat %2 Aufzeichnungen verloren (eine Lücke in der Kurve)</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="288"/>
        <source>channel %1: the controller restarted (its clock went back from %2 s to %3 s); the trace starts again</source>
        <translation>Kanal %1: Der Controller wurde neu gestartet (seine Uhr ging von %2 s auf %3 s zurück); die Kurve beginnt neu</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="300"/>
        <source>after the restart</source>
        <translation>nach dem Neustart</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="356"/>
        <source>no session is open: the model cannot be kept</source>
        <translation>Keine Sitzung geöffnet: Das Modell kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="376"/>
        <source>channel %1 controls with %2 (%3): %4</source>
        <translation>Kanal %1 regelt mit %2 (%3): %4</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="470"/>
        <source>not connected: the gains were not sent</source>
        <translation>Nicht verbunden: Die Verstärkungen wurden nicht gesendet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="473"/>
        <source>channel %1: reference path refused: %2</source>
        <translation>Kanal %1: Referenzpfad abgelehnt: %2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="483"/>
        <source>channel %1 runs Kp %2, Ki %3, Kd %4, N %5, b %6, c %7</source>
        <translation>Kanal %1 läuft mit Kp %2, Ki %3, Kd %4, N %5, b %6, c %7</translation>
    </message>
    <message numerus="yes">
        <location filename="../core/session/app_session.cpp" line="492"/>
        <source>; reference path: %n impulse(s) over %1 s</source>
        <translation>
            <numerusform>; Referenzpfad: %n Impuls über %1 s</numerusform>
            <numerusform>; Referenzpfad: %n Impulse über %1 s</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="443"/>
        <source>PID gains</source>
        <translation>PID-Parameter</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="266"/>
        <source>%1 records/s of channels %2, as asked</source>
        <translation>%1 Datensätze/s der Kanäle %2, wie verlangt</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="414"/>
        <source>switching the PI inverse on</source>
        <translation>Einschalten der PI-Inversen</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="415"/>
        <source>switching the PI inverse off</source>
        <translation>Ausschalten der PI-Inversen</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="432"/>
        <source>the inverse&apos;s cascade form</source>
        <translation>die Kaskadenform der Inversen</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="433"/>
        <source>the inverse&apos;s feedforward form</source>
        <translation>die Vorsteuerungsform der Inversen</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="448"/>
        <source>switching the reference path off</source>
        <translation>Ausschalten des Referenzpfads</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="456"/>
        <source>reference path</source>
        <translation>Referenzpfad</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="460"/>
        <source>switching the reference path on</source>
        <translation>Einschalten des Referenzpfads</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="495"/>
        <source>; through the PI inverse</source>
        <translation>; über die PI-Inverse</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="526"/>
        <source>channel %1: %2 failed: %3</source>
        <translation>Kanal %1: %2 fehlgeschlagen: %3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="537"/>
        <source>%1; the previous design was restored</source>
        <translation>%1; der vorherige Entwurf wurde wiederhergestellt</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="538"/>
        <source>%1; restoring the previous design failed too (%2: %3)</source>
        <translation>%1; auch das Wiederherstellen des vorherigen Entwurfs schlug fehl (%2: %3)</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="552"/>
        <source>channel %1: the design it runs could not be read (%2): nothing was sent</source>
        <translation>Kanal %1: der laufende Entwurf konnte nicht gelesen werden (%2): nichts wurde gesendet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="573"/>
        <source>reading the design back</source>
        <translation>das Zurücklesen des Entwurfs</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="575"/>
        <source>the gains&apos; read-back</source>
        <translation>das Zurücklesen der Verstärkungen</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="576"/>
        <source>the device runs other gains than were sent</source>
        <translation>das Gerät arbeitet mit anderen Verstärkungen als gesendet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="578"/>
        <source>the reference path&apos;s read-back</source>
        <translation>das Zurücklesen des Führungspfads</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="580"/>
        <source>the device still runs a reference path</source>
        <translation>das Gerät arbeitet noch mit einem Führungspfad</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="581"/>
        <source>the device runs another reference path than was sent</source>
        <translation>das Gerät arbeitet mit einem anderen Führungspfad als gesendet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="584"/>
        <location filename="../core/session/app_session.cpp" line="588"/>
        <source>the PI inverse&apos;s read-back</source>
        <translation>das Zurücklesen der PI-Inversen</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="585"/>
        <source>the inverse is not on</source>
        <translation>die Inverse ist nicht eingeschaltet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="586"/>
        <source>the inverse is not off</source>
        <translation>die Inverse ist nicht ausgeschaltet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="589"/>
        <source>the inverse runs in the cascade form, not the feedforward form the design is for</source>
        <translation>die Inverse läuft in der Kaskadenform, nicht in der Vorsteuerungsform, für die der Entwurf gemacht ist</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="671"/>
        <source>run %1 was interrupted (the program or the machine stopped during it); its data up to then is kept</source>
        <translation>Lauf %1 wurde unterbrochen (Programm oder Rechner hielten währenddessen an); seine Daten bis dahin bleiben erhalten</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="675"/>
        <source>session %1</source>
        <translation>Sitzung %1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="685"/>
        <source>an experiment is running: the session cannot change now</source>
        <translation>Ein Experiment läuft: Die Sitzung kann jetzt nicht gewechselt werden</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="728"/>
        <source>not connected: the %1 was not started</source>
        <translation>Nicht verbunden: %1 wurde nicht gestartet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="730"/>
        <source>channel %1 is already running a %2</source>
        <translation>Auf Kanal %1 läuft bereits: %2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="752"/>
        <source>%1 on channel %2 started</source>
        <translation>%1 auf Kanal %2 gestartet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="770"/>
        <source>%1 on channel %2 (run %3)</source>
        <translation>%1 auf Kanal %2 (Lauf %3)</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="775"/>
        <source>%1 completed</source>
        <translation>%1 abgeschlossen</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="777"/>
        <source>%1 cancelled: the channel is at 0 V in open loop</source>
        <translation>%1 abgebrochen: Der Kanal steht bei 0 V im offenen Regelkreis</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="780"/>
        <source>%1 failed: %2</source>
        <translation>%1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="782"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="843"/>
        <source>not connected: the move of channel %1 to %2 nm was not sent</source>
        <translation>nicht verbunden: die Bewegung von Kanal %1 auf %2 nm wurde nicht gesendet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="852"/>
        <source>channel %1 (%2): moving to %3 nm</source>
        <translation>Kanal %1 (%2): fährt auf %3 nm</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="856"/>
        <source>channel %1: move to %2 nm refused: %3</source>
        <translation>Kanal %1: Bewegung auf %2 nm abgelehnt: %3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="864"/>
        <source>not connected: the move of manipulator %1 was not sent</source>
        <translation>nicht verbunden: die Bewegung von Manipulator %1 wurde nicht gesendet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="878"/>
        <source>manipulator %1: moving to %2 nm</source>
        <translation>Manipulator %1: fährt auf %2 nm</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="880"/>
        <source>manipulator %1: move to %2 nm refused: %3</source>
        <translation>Manipulator %1: Bewegung auf %2 nm abgelehnt: %3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="897"/>
        <source>channel %1: positioning settings refused: %2</source>
        <translation>Kanal %1: Positioniereinstellungen abgelehnt: %2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="906"/>
        <source>the controller saved its settings to register %1 (*SAV %1)</source>
        <translation>der Controller hat seine Einstellungen in Register %1 gespeichert (*SAV %1)</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="907"/>
        <source>the controller did not save its settings: %1</source>
        <translation>der Controller hat seine Einstellungen nicht gespeichert: %1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="912"/>
        <source>the controller recalled register %1 (*RCL %1)</source>
        <translation>der Controller hat Register %1 geladen (*RCL %1)</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="915"/>
        <source>after the recall</source>
        <translation>nach dem Laden</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1048"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1053"/>
        <source>%1 V</source>
        <translation>%1 V</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1059"/>
        <source>%1 steps at %2</source>
        <translation>%1 macht Schritte mit %2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1060"/>
        <source>%1: %2 refused: %3</source>
        <translation>%1: %2 abgelehnt: %3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="913"/>
        <source>the controller did not recall register %1: %2</source>
        <translation>der Controller hat Register %1 nicht geladen: %2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="945"/>
        <source>controller settings read back %1: no channel runs a design</source>
        <translation>Controller-Einstellungen zurückgelesen %1: kein Kanal fährt einen Entwurf</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="947"/>
        <source>controller settings read back %1: designs on channels %2; PI models on channels %3</source>
        <translation>Controller-Einstellungen zurückgelesen %1: Entwürfe auf den Kanälen %2; PI-Modelle auf den Kanälen %3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="950"/>
        <location filename="../core/session/app_session.cpp" line="951"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="962"/>
        <source>not connected: the run of %1 steps on %2 was not sent</source>
        <translation>Nicht verbunden: Der Lauf von %1 Schritten auf %2 wurde nicht gesendet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="980"/>
        <source>%1: the run of %2 steps was refused: %3</source>
        <translation>%1: Der Lauf von %2 Schritten wurde abgelehnt: %3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="992"/>
        <source>%1: the run of %2 steps was replaced after %3 steps by a new one</source>
        <translation>%1: Der Lauf von %2 Schritten wurde nach %3 Schritten durch einen neuen ersetzt</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="996"/>
        <source>%1: the run of %2 steps was replaced by a new one</source>
        <translation>%1: Der Lauf von %2 Schritten wurde durch einen neuen ersetzt</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1007"/>
        <source>%1: run of %2 steps started from count %3</source>
        <translation>%1: Lauf von %2 Schritten ab Zählerstand %3 gestartet</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1025"/>
        <source>%1: stop refused: %2</source>
        <translation>%1: Anhalten abgelehnt: %2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1028"/>
        <source>%1 stopped</source>
        <translation>%1 angehalten</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1042"/>
        <source>%1: step count zeroed</source>
        <translation>%1: Schrittzähler auf null gesetzt</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1038"/>
        <source>%1: zeroing the count refused: %2</source>
        <translation>%1: Nullsetzen des Zählers abgelehnt: %2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1149"/>
        <source>%1: run of %2 steps done, count %3</source>
        <translation>%1: Lauf von %2 Schritten fertig, Zählerstand %3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1154"/>
        <source>stopped by the operator</source>
        <translation>vom Bediener angehalten</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1157"/>
        <source>emergency stop</source>
        <translation>Not-Aus</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1160"/>
        <source>stopped by the controller: E-stop, watchdog, *RST or another host</source>
        <translation>vom Controller angehalten: Not-Aus, Watchdog, *RST oder ein anderer Rechner</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1164"/>
        <source>%1: run of %2 steps stopped after %3 (%4), count %5</source>
        <translation>%1: Lauf von %2 Schritten nach %3 angehalten (%4), Zählerstand %5</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1172"/>
        <source>%1: run of %2 steps stopped (%3), count %4</source>
        <translation>%1: Lauf von %2 Schritten angehalten (%3), Zählerstand %4</translation>
    </message>
</context>
<context>
    <name>piezo::session::OnlineModel</name>
    <message>
        <location filename="../core/session/online_model.cpp" line="146"/>
        <source>channel %1: the excitation ended with the link (the device&apos;s watchdog ramps the outputs to 0 V)</source>
        <translation>Kanal %1: Die Anregung endete mit der Verbindung (der Watchdog des Geräts fährt die Ausgänge auf 0 V)</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="164"/>
        <source>The structure must have 1 to 6 poles, not %1.</source>
        <translation>Die Struktur muss 1 bis 6 Pole haben, nicht %1.</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="166"/>
        <source>The structure&apos;s zeros (%1) must be at least 0 and fewer than its poles (%2).</source>
        <translation>Die Nullstellen der Struktur (%1) müssen mindestens 0 und weniger als ihre Pole (%2) sein.</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="170"/>
        <source>The window must be a positive number of seconds.</source>
        <translation>Das Fenster muss eine positive Anzahl Sekunden sein.</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="174"/>
        <source>The window must hold at least %1 samples: %2 s at the live rate of %3 Hz holds %4.</source>
        <translation>Das Fenster muss mindestens %1 Abtastwerte enthalten: %2 s bei der Live-Rate von %3 Hz enthalten %4.</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="182"/>
        <source>The window must fit in the channel&apos;s buffer: %1 s at %2 Hz is more than its %3 samples.</source>
        <translation>Das Fenster muss in den Puffer des Kanals passen: %1 s bei %2 Hz sind mehr als seine %3 Abtastwerte.</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="188"/>
        <source>The period must be a positive number of seconds.</source>
        <translation>Die Periode muss eine positive Anzahl Sekunden sein.</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="195"/>
        <source>online model: options refused: %1</source>
        <translation>Online-Modell: Optionen abgelehnt: %1</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="218"/>
        <source>channel %1 does not exist (1 to %2)</source>
        <translation>Kanal %1 gibt es nicht (1 bis %2)</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="336"/>
        <source>channel %1&apos;s buffer was reset (the controller restarted): the next fit waits for %2 s of new data</source>
        <translation>Der Puffer von Kanal %1 wurde zurückgesetzt (der Controller wurde neu gestartet): Der nächste Fit wartet auf %2 s neuer Daten</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="344"/>
        <source>the previous fit is still running: the window ending at %1 s was skipped (a longer period or a shorter window avoids this)</source>
        <translation>Der vorige Fit läuft noch: Das Fenster bis %1 s wurde übersprungen (eine längere Periode oder ein kürzeres Fenster vermeidet das)</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="397"/>
        <source>the fit of the window failed: %1</source>
        <translation>Der Fit des Fensters ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="436"/>
        <source>not connected: channel %1 was not excited</source>
        <translation>Nicht verbunden: Kanal %1 wurde nicht angeregt</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="438"/>
        <source>another host holds control of the controller: channel %1 was not excited</source>
        <translation>Ein anderer Rechner hat die Steuerung des Controllers: Kanal %1 wurde nicht angeregt</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="442"/>
        <source>channel %1 is running a %2: cancel it first</source>
        <translation>Auf Kanal %1 läuft %2: zuerst abbrechen</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="446"/>
        <source>channel %1 is in closed loop: open its loop (Position page) before exciting it for the online model</source>
        <translation>Kanal %1 ist im geschlossenen Regelkreis: öffnen Sie seinen Regelkreis (Seite Position), bevor Sie ihn für das Online-Modell anregen</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="453"/>
        <source>the excitation&apos;s levels must be within 0..150 V, not %1..%2 V</source>
        <translation>Die Stufen der Anregung müssen in 0..150 V liegen, nicht %1..%2 V</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="457"/>
        <source>the excitation&apos;s low level (%1 V) must be below its high level (%2 V)</source>
        <translation>Die untere Stufe der Anregung (%1 V) muss unter der oberen (%2 V) liegen</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="461"/>
        <source>the excitation&apos;s period must be a positive number of seconds</source>
        <translation>Die Periode der Anregung muss eine positive Anzahl Sekunden sein</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="463"/>
        <source>the excitation needs at least one cycle, not %1</source>
        <translation>Die Anregung braucht mindestens einen Zyklus, nicht %1</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="476"/>
        <source>channel %1: online-model staircase %2..%3 V, %4 cycles of %5 s</source>
        <translation>Kanal %1: Online-Modell-Treppe %2..%3 V, %4 Zyklen zu %5 s</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="491"/>
        <source>channel %1: the sine excitation was refused: %2</source>
        <translation>Kanal %1: Die Sinusanregung wurde abgelehnt: %2</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="493"/>
        <source>channel %1: online-model sine %2..%3 V, %4 cycles of %5 s</source>
        <translation>Kanal %1: Online-Modell-Sinus %2..%3 V, %4 Zyklen zu %5 s</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="518"/>
        <source>channel %1: the staircase excitation was refused: %2</source>
        <translation>Kanal %1: Die Treppenanregung wurde abgelehnt: %2</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="542"/>
        <source>channel %1: the excitation is done</source>
        <translation>Kanal %1: Die Anregung ist beendet</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="545"/>
        <source>channel %1: the excitation was aborted (%2)</source>
        <translation>Kanal %1: Die Anregung wurde abgebrochen (%2)</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="554"/>
        <source>channel %1: the excitation was stopped (the output holds its last value)</source>
        <translation>Kanal %1: Die Anregung wurde gestoppt (der Ausgang hält seinen letzten Wert)</translation>
    </message>
</context>
<context>
    <name>piezo::session::Positioner</name>
    <message>
        <location filename="../core/session/positioner.cpp" line="61"/>
        <source>the link to the controller was lost</source>
        <translation>die Verbindung zum Controller ging verloren</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="67"/>
        <source>emergency stop: every output ramps to 0 V</source>
        <translation>Not-Halt: jeder Ausgang fährt auf 0 V</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="96"/>
        <source>there is no channel %1</source>
        <translation>es gibt keinen Kanal %1</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="98"/>
        <location filename="../core/session/positioner.cpp" line="172"/>
        <source>not connected: channel %1 was not moved</source>
        <translation>nicht verbunden: Kanal %1 wurde nicht bewegt</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="100"/>
        <location filename="../core/session/positioner.cpp" line="174"/>
        <source>channel %1: the target is not a number</source>
        <translation>Kanal %1: das Ziel ist keine Zahl</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="102"/>
        <location filename="../core/session/positioner.cpp" line="176"/>
        <location filename="../core/session/positioner.cpp" line="262"/>
        <source>channel %1 is running an experiment: cancel it first</source>
        <translation>Kanal %1 führt ein Experiment aus: zuerst abbrechen</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="107"/>
        <source>close it (Loop: closed) to move with the design the controller runs</source>
        <translation>schließen Sie ihn (Regelkreis: geschlossen), um mit dem Entwurf des Controllers zu fahren</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="110"/>
        <source>no design is applied (Tune PID); the PI model&apos;s inverse can position it open loop (Loop: open, PI inverse)</source>
        <translation>kein Entwurf angewendet (PID abstimmen); die Inverse des PI-Modells kann ihn offen positionieren (Regelkreis: offen, PI-Inverse)</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="114"/>
        <source>no design is applied (Tune PID) and no PI model is on the controller (Verify)</source>
        <translation>kein Entwurf angewendet (PID abstimmen) und kein PI-Modell im Controller (Verifizieren)</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="116"/>
        <source>channel %1: the loop is open: %2</source>
        <translation>Kanal %1: der Regelkreis ist offen: %2</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="120"/>
        <source>channel %1: %2 nm is below the soft limit %3 nm</source>
        <translation>Kanal %1: %2 nm liegt unter der Softgrenze %3 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="123"/>
        <source>channel %1: %2 nm is above the soft limit %3 nm</source>
        <translation>Kanal %1: %2 nm liegt über der Softgrenze %3 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="147"/>
        <location filename="../core/session/positioner.cpp" line="471"/>
        <source>there is no manipulator %1</source>
        <translation>es gibt keinen Manipulator %1</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="178"/>
        <source>channel %1 is not in open loop through the PI inverse</source>
        <translation>Kanal %1 ist nicht im offenen Betrieb über die PI-Inverse</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="180"/>
        <source>channel %1: %2 nm is beyond the soft limits %3 .. %4 nm</source>
        <translation>Kanal %1: %2 nm liegt außerhalb der Softgrenzen %3 .. %4 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="190"/>
        <source>channel %1: open loop through the PI inverse to %2 nm</source>
        <translation>Kanal %1: offen über die PI-Inverse auf %2 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="192"/>
        <source>channel %1: open-loop position %2 nm refused: %3</source>
        <translation>Kanal %1: offene Position %2 nm abgelehnt: %3</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="221"/>
        <source>stopped by the operator</source>
        <translation>vom Bediener gestoppt</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="226"/>
        <source>manipulator %1: stop refused: %2</source>
        <translation>Manipulator %1: Stopp abgelehnt: %2</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="230"/>
        <source>manipulator %1 stopped</source>
        <translation>Manipulator %1 gestoppt</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="260"/>
        <source>not connected</source>
        <translation>nicht verbunden</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="265"/>
        <source>channel %1 runs no design: apply one on Tune PID before closing its loop</source>
        <translation>Kanal %1 hat keinen Entwurf: wenden Sie einen unter PID abstimmen an, bevor Sie den Regelkreis schließen</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="268"/>
        <source>channel %1 holds no PI model: fit one on Verify before positioning through its inverse</source>
        <translation>Kanal %1 hat kein PI-Modell: passen Sie eines unter Verifizieren an, bevor Sie über seine Inverse positionieren</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="285"/>
        <source>channel %1: loop %2</source>
        <translation>Kanal %1: Regelkreis %2</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="288"/>
        <source>channel %1: loop %2 refused: %3</source>
        <translation>Kanal %1: Regelkreis %2 abgelehnt: %3</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="324"/>
        <source>not connected: the limits of channel %1 were not sent</source>
        <translation>nicht verbunden: die Grenzen von Kanal %1 wurden nicht gesendet</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="326"/>
        <source>channel %1: the lower limit (%2 nm) must be below the upper (%3 nm)</source>
        <translation>Kanal %1: die untere Grenze (%2 nm) muss unter der oberen (%3 nm) liegen</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="329"/>
        <source>channel %1: the controller&apos;s settings are not read yet</source>
        <translation>Kanal %1: die Einstellungen des Controllers sind noch nicht gelesen</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="341"/>
        <source>channel %1: soft limits %2 .. %3 nm</source>
        <translation>Kanal %1: Softgrenzen %2 .. %3 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="356"/>
        <source>Park</source>
        <translation>Parkposition</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="356"/>
        <source>Work</source>
        <translation>Arbeitsposition</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="374"/>
        <location filename="../core/session/positioner.cpp" line="412"/>
        <source>no session is open</source>
        <translation>keine Sitzung geöffnet</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="377"/>
        <source>manipulator %1: position &apos;%2&apos; stored at (%3, %4, %5) nm</source>
        <translation>Manipulator %1: Position „%2“ bei (%3, %4, %5) nm gespeichert</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="387"/>
        <source>not connected: there is no present position to store</source>
        <translation>nicht verbunden: es gibt keine aktuelle Position zum Speichern</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="444"/>
        <source>retract Z to %1 nm</source>
        <translation>Z auf %1 nm zurückziehen</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="450"/>
        <source>X, Y to (%1, %2) nm, Z held at %3 nm</source>
        <translation>X, Y auf (%1, %2) nm, Z bei %3 nm gehalten</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="457"/>
        <source>Z to %1 nm</source>
        <translation>Z auf %1 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="474"/>
        <source>manipulator %1 is already going to a position: stop it first</source>
        <translation>Manipulator %1 fährt bereits eine Position an: zuerst stoppen</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="487"/>
        <source>manipulator %1: going to (%2, %3, %4) nm: %5</source>
        <translation>Manipulator %1: fährt nach (%2, %3, %4) nm: %5</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="515"/>
        <source>stage %1 was refused by the controller: %2</source>
        <translation>Schritt %1 wurde vom Controller abgelehnt: %2</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="541"/>
        <source>stage %1 was refused: %2</source>
        <translation>Schritt %1 wurde abgelehnt: %2</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="595"/>
        <source>the loop of channel %1 (%2) opened</source>
        <translation>der Regelkreis von Kanal %1 (%2) wurde geöffnet</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="606"/>
        <source>stage %1 is out of reach: an output sits at 0 V or 150 V off target</source>
        <translation>Schritt %1 ist nicht erreichbar: ein Ausgang steht abseits des Ziels auf 0 V oder 150 V</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="613"/>
        <source>arrived</source>
        <translation>angekommen</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="622"/>
        <source>manipulator %1: go-to %2: %3; where it is: %4</source>
        <translation>Manipulator %1: Anfahrt %2: %3; Stand: %4</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="624"/>
        <source>done</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="624"/>
        <source>ended</source>
        <translation>beendet</translation>
    </message>
</context>
<context>
    <name>piezo::session::RunFigures</name>
    <message>
        <location filename="../core/session/run_figures.cpp" line="224"/>
        <source>&lt;b&gt;Zero position %1&lt;/b&gt; (%2 counts), std %3, drift %4 (%5 over the run)%6 — %7 samples in %8</source>
        <translation>&lt;b&gt;Nullposition %1&lt;/b&gt; (%2 Counts), Std.-Abw. %3, Drift %4 (%5 über den Lauf)%6 — %7 Abtastwerte in %8</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="227"/>
        <location filename="../core/session/run_figures.cpp" line="229"/>
        <location filename="../core/session/run_figures.cpp" line="231"/>
        <source>nm</source>
        <translation>nm</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="230"/>
        <source>nm/s</source>
        <translation>nm/s</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="233"/>
        <source> &lt;span style=&apos;color:#b06000&apos;&gt;drift warning&lt;/span&gt;</source>
        <translation> &lt;span style=&apos;color:#b06000&apos;&gt;Driftwarnung&lt;/span&gt;</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="236"/>
        <location filename="../core/session/run_figures.cpp" line="319"/>
        <location filename="../core/session/run_figures.cpp" line="323"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="238"/>
        <source>The readings at rest and their mean</source>
        <translation>Die Messwerte in Ruhe und ihr Mittelwert</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="119"/>
        <location filename="../core/session/run_figures.cpp" line="239"/>
        <location filename="../core/session/run_figures.cpp" line="330"/>
        <location filename="../core/session/run_figures.cpp" line="456"/>
        <location filename="../core/session/run_figures.cpp" line="476"/>
        <source>time from the start [s]</source>
        <translation>Zeit ab Beginn [s]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="239"/>
        <location filename="../core/session/run_figures.cpp" line="457"/>
        <source>displacement [nm]</source>
        <translation>Auslenkung [nm]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="241"/>
        <source>readings</source>
        <translation>Messwerte</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="251"/>
        <source>&lt;b&gt;y = %1&lt;/b&gt; (counts against DAC code u, eq. (2)), R² %2, RMSE %3 counts; hysteresis &lt;b&gt;%4% of range&lt;/b&gt;; %5 levels of %6</source>
        <translation>&lt;b&gt;y = %1&lt;/b&gt; (Counts über DAC-Code u, Gl. (2)), R² %2, RMSE %3 Counts; Hysterese &lt;b&gt;%4% des Bereichs&lt;/b&gt;; %5 von %6 Stufen</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="263"/>
        <source>The sweep&apos;s branches and eq. (2)&apos;s line (Fig. 5)</source>
        <translation>Die Äste des Sweeps und die Gerade aus Gl. (2) (Abb. 5)</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="120"/>
        <location filename="../core/session/run_figures.cpp" line="264"/>
        <location filename="../core/session/run_figures.cpp" line="269"/>
        <source>output [V]</source>
        <translation>Ausgang [V]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="264"/>
        <location filename="../core/session/run_figures.cpp" line="331"/>
        <location filename="../core/session/run_figures.cpp" line="477"/>
        <source>sensor [counts]</source>
        <translation>Sensor [Counts]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="265"/>
        <location filename="../core/session/run_figures.cpp" line="270"/>
        <source>ascending</source>
        <translation>aufsteigend</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="266"/>
        <location filename="../core/session/run_figures.cpp" line="271"/>
        <source>descending</source>
        <translation>absteigend</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="268"/>
        <source>The residuals of eq. (2)&apos;s line</source>
        <translation>Die Residuen der Geraden aus Gl. (2)</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="269"/>
        <source>residual [counts]</source>
        <translation>Residuum [Counts]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="283"/>
        <source>fit (eq. 2)</source>
        <translation>Fit (Gl. 2)</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="310"/>
        <source>Step %1 → %2 DAC codes: %3 → %4 counts, static gain &lt;b&gt;%5 counts/code&lt;/b&gt;; settling (%6% band) &lt;b&gt;%7&lt;/b&gt;%8; %9 samples at %10</source>
        <translation>Sprung %1 → %2 DAC-Codes: %3 → %4 Counts, statische Verstärkung &lt;b&gt;%5 Counts/Code&lt;/b&gt;; Einschwingzeit (%6%-Band) &lt;b&gt;%7&lt;/b&gt;%8; %9 Abtastwerte mit %10</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="321"/>
        <source> (not settled before the end of the record)</source>
        <translation> (vor dem Ende der Aufzeichnung nicht eingeschwungen)</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="329"/>
        <source>The step response with its settling band</source>
        <translation>Die Sprungantwort mit ihrem Einschwingband</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="333"/>
        <location filename="../core/session/run_figures.cpp" line="336"/>
        <source>response</source>
        <translation>Antwort</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="342"/>
        <source>step</source>
        <translation>Sprung</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="345"/>
        <source>settled</source>
        <translation>eingeschwungen</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="119"/>
        <source>The output</source>
        <translation>Der Ausgang</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="121"/>
        <source>output</source>
        <translation>Ausgang</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="303"/>
        <source>A step test recorded elsewhere and imported (piezoctl import): %1 samples; its record as the file gave it, without the figures a recorded test computes</source>
        <translation>Ein anderswo aufgezeichneter und importierter Sprungversuch (piezoctl import): %1 Abtastwerte; seine Aufzeichnung, wie die Datei sie gab, ohne die Kennwerte, die ein aufgezeichneter Versuch berechnet</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="328"/>
        <source>The step response</source>
        <translation>Die Sprungantwort</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="331"/>
        <source>position [nm]</source>
        <translation>Position [nm]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="352"/>
        <source>Worst error &lt;b&gt;%1% of range&lt;/b&gt; (eqs. (8)-(9)) over %2 targets</source>
        <translation>Größter Fehler &lt;b&gt;%1% des Bereichs&lt;/b&gt; (Gl. (8)-(9)) über %2 Ziele</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="356"/>
        <location filename="../core/session/run_figures.cpp" line="360"/>
        <location filename="../core/session/run_figures.cpp" line="366"/>
        <source>target [counts]</source>
        <translation>Ziel [Counts]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="356"/>
        <source>input [code]</source>
        <translation>Eingang [Code]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="357"/>
        <source>measured [counts]</source>
        <translation>Gemessen [Counts]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="357"/>
        <source>error [counts]</source>
        <translation>Fehler [Counts]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="358"/>
        <location filename="../core/session/run_figures.cpp" line="366"/>
        <source>error [% of range]</source>
        <translation>Fehler [% des Bereichs]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="359"/>
        <source>Target against measured (eqs. (8)-(9))</source>
        <translation>Ziel gegen Messung (Gl. (8)-(9))</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="360"/>
        <source>output [counts]</source>
        <translation>Ausgang [Counts]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="362"/>
        <source>target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="363"/>
        <location filename="../core/session/run_figures.cpp" line="419"/>
        <location filename="../core/session/run_figures.cpp" line="448"/>
        <location filename="../core/session/run_figures.cpp" line="464"/>
        <location filename="../core/session/run_figures.cpp" line="553"/>
        <source>measured</source>
        <translation>gemessen</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="365"/>
        <source>The error at each target</source>
        <translation>Der Fehler an jedem Ziel</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="368"/>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="392"/>
        <source>PID Kp %1, Ki %2, Kd %3, N %4 on the device; prediction off by &lt;b&gt;%5 nm RMS&lt;/b&gt; (max %6 nm); model: %7</source>
        <translation>PID Kp %1, Ki %2, Kd %3, N %4 auf dem Gerät; Vorhersage weicht um &lt;b&gt;%5 nm RMS&lt;/b&gt; ab (max. %6 nm); Modell: %7</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="406"/>
        <source>rise time [s]</source>
        <translation>Anstiegszeit [s]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="407"/>
        <source>overshoot [%]</source>
        <translation>Überschwingen [%]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="408"/>
        <source>undershoot [%]</source>
        <translation>Unterschwingen [%]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="409"/>
        <source>settling 2% [s]</source>
        <translation>Einschwingzeit 2% [s]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="411"/>
        <source>steady-state error [nm]</source>
        <translation>Bleibende Regelabweichung [nm]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="412"/>
        <source>IAE</source>
        <translation>IAE</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="414"/>
        <source>tracking RMS [% of span]</source>
        <translation>Folgefehler RMS [% der Spanne]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="416"/>
        <source>tracking max [% of span]</source>
        <translation>Folgefehler max. [% der Spanne]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="417"/>
        <source>max output [V]</source>
        <translation>Größter Ausgang [V]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="419"/>
        <source>figure</source>
        <translation>Kennwert</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="420"/>
        <location filename="../core/session/run_figures.cpp" line="450"/>
        <source>predicted</source>
        <translation>vorhergesagt</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="434"/>
        <source>Measured over predicted, about the rest position</source>
        <translation>Gemessen über vorhergesagt, um die Ruhelage</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="435"/>
        <source>time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="436"/>
        <source>position about rest [counts]</source>
        <translation>Position gegenüber der Ruhelage [Counts]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="445"/>
        <source>reference</source>
        <translation>Führungsgröße</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="455"/>
        <source>Measured and setpoint</source>
        <translation>Gemessen und Sollwert</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="459"/>
        <source>setpoint</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="480"/>
        <source>The stored table cannot be read: %1</source>
        <translation>Die gespeicherte Tabelle kann nicht gelesen werden: %1</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="481"/>
        <location filename="../core/session/run_figures.cpp" line="575"/>
        <source>The record</source>
        <translation>Die Aufzeichnung</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="482"/>
        <location filename="../core/session/run_figures.cpp" line="576"/>
        <source>recorded</source>
        <translation>aufgezeichnet</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="499"/>
        <source>Recommended &lt;b&gt;%1&lt;/b&gt;: fit %2 %, R² %3 % on %4 samples at %5 s. %6</source>
        <translation>Empfohlen &lt;b&gt;%1&lt;/b&gt;: Fit %2 %, R² %3 % auf %4 Abtastwerten zu %5 s. %6</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="508"/>
        <source>No stable model to recommend, %1 samples at %2 s.</source>
        <translation>Kein stabiles Modell zu empfehlen, %1 Abtastwerte zu %2 s.</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="512"/>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="512"/>
        <source>structure</source>
        <translation>Struktur</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="512"/>
        <source>G(s)</source>
        <translation>G(s)</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="513"/>
        <source>fit %</source>
        <translation>Fit %</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="513"/>
        <source>R² %</source>
        <translation>R² %</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="515"/>
        <source>validation fit %</source>
        <translation>Validierungs-Fit %</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="515"/>
        <source>validation R² %</source>
        <translation>Validierungs-R² %</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="517"/>
        <source>remarks</source>
        <translation>Bemerkungen</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="522"/>
        <source>recommended</source>
        <translation>empfohlen</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="524"/>
        <source>unstable</source>
        <translation>instabil</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="526"/>
        <source>non-minimum-phase</source>
        <translation>nicht minimalphasig</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="538"/>
        <source>Fit %: 100 (1 − |y − ŷ| / |y − mean y|), NRMSE as MATLAB&apos;s compare; it ranks and recommends. R² %: 100 (1 − |y − ŷ|² / |y − mean y|²), the coefficient of determination: the paper&apos;s fitting rate, as far as its numbers show. Ranked by fit%1: %2. Ranked by %3: %4.</source>
        <translation>Fit %: 100 (1 − |y − ŷ| / |y − mean y|), NRMSE wie MATLABs compare; danach wird gereiht und empfohlen. R² %: 100 (1 − |y − ŷ|² / |y − mean y|²), das Bestimmtheitsmaß: die „fitting rate“ des Artikels, soweit seine Zahlen zeigen. Nach Fit gereiht%1: %2. Nach %3 gereiht: %4.</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="543"/>
        <source> (validation)</source>
        <translation> (Validierung)</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="550"/>
        <source>The step record and the recommended model&apos;s output</source>
        <translation>Die Sprungaufzeichnung und der Ausgang des empfohlenen Modells</translation>
    </message>
</context>
<context>
    <name>piezo::session::SessionReport</name>
    <message>
        <location filename="../core/session/session_report.cpp" line="73"/>
        <source>%1 — channel %2 (%3), run %4</source>
        <translation>%1 — Kanal %2 (%3), Lauf %4</translation>
    </message>
    <message>
        <location filename="../core/session/session_report.cpp" line="91"/>
        <source>%1 (%2): G(s) = %3, fit %4 %, R² %5 %</source>
        <translation>%1 (%2): G(s) = %3, Fit %4 %, R² %5 %</translation>
    </message>
    <message>
        <location filename="../core/session/session_report.cpp" line="102"/>
        <source>Model and PID trials — channel %1 (%2)</source>
        <translation>Modell und PID-Versuche — Kanal %1 (%2)</translation>
    </message>
</context>
<context>
    <name>piezo::ui::AxisBar</name>
    <message>
        <location filename="../ui/widgets/axis_bar.cpp" line="33"/>
        <source>output %1 V of 0-150 V; position %2 nm on %3 .. %4 nm%5</source>
        <translation>Ausgang %1 V von 0-150 V; Position %2 nm auf %3 .. %4 nm%5</translation>
    </message>
    <message>
        <location filename="../ui/widgets/axis_bar.cpp" line="39"/>
        <source> (the soft limits)</source>
        <translation> (die Softgrenzen)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/axis_bar.cpp" line="40"/>
        <source> (no soft limits set)</source>
        <translation> (keine Softgrenzen gesetzt)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/axis_bar.cpp" line="41"/>
        <source>not connected</source>
        <translation>nicht verbunden</translation>
    </message>
    <message>
        <location filename="../ui/widgets/axis_bar.cpp" line="105"/>
        <source>%1 V</source>
        <translation>%1 V</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ChannelOverview</name>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="25"/>
        <source>Ch</source>
        <translation>Kan.</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="25"/>
        <source>nm</source>
        <translation>nm</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="25"/>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="25"/>
        <source>Loop</source>
        <translation>Servo</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="25"/>
        <source>Seq</source>
        <translation>Seq.</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="27"/>
        <source>closed: the servo loop holds the position; open: the output is set directly</source>
        <translation>ein: der Regelkreis hält die Position (Servo ein); aus: der Ausgang wird direkt gesetzt</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="53"/>
        <source>Channel %1: manipulator %2, axis %3</source>
        <translation>Kanal %1: Manipulator %2, Achse %3</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="41"/>
        <location filename="../ui/widgets/channel_overview.cpp" line="113"/>
        <source>closed</source>
        <translation>ein</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="113"/>
        <source>open</source>
        <translation>aus</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="120"/>
        <source>a sequence or an experiment is running</source>
        <translation>Eine Sequenz oder ein Experiment läuft</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="120"/>
        <source>idle</source>
        <translation>bereit</translation>
    </message>
</context>
<context>
    <name>piezo::ui::DeviceBar</name>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="22"/>
        <source>Baseline: the paper&apos;s gains</source>
        <translation>Vergleich mit dem Artikel</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="23"/>
        <source>Baseline: the applied gains</source>
        <translation>Vergleich mit dem Gerät</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="24"/>
        <source>What the prediction is compared with</source>
        <translation>Womit die Vorhersage verglichen wird</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="25"/>
        <source>&amp;Apply to device</source>
        <translation>&amp;Übertragen</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="26"/>
        <source>Send the gains to the channel&apos;s servo, bumpless (Ctrl+Shift+A)</source>
        <translation>Die Verstärkungen stoßfrei an das Servo des Kanals senden (Ctrl+Shift+A)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="28"/>
        <source>Re&amp;vert</source>
        <translation>&amp;Verwerfen</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="28"/>
        <source>Back to the gains the device runs</source>
        <translation>Zurück zu den Verstärkungen, mit denen das Gerät läuft</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="29"/>
        <source>&amp;Run closed-loop step</source>
        <translation>Regelkreis-Sprung &amp;fahren</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="30"/>
        <source>The closed-loop test with these gains; the measured response is drawn over the prediction (Ctrl+R)</source>
        <translation>Der Test im geschlossenen Regelkreis mit diesen Verstärkungen; die gemessene Antwort wird über die Vorhersage gezeichnet (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="51"/>
        <source>No prediction: %1</source>
        <translation>Keine Vorhersage: %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="53"/>
        <source>&lt;b&gt;Unstable loop&lt;/b&gt;: these gains cannot be applied</source>
        <translation>&lt;b&gt;Instabiler Regelkreis&lt;/b&gt;: Diese Verstärkungen können nicht angewandt werden</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="55"/>
        <source>The device&apos;s gains are not known yet (not connected)</source>
        <translation>Die Verstärkungen des Geräts sind noch nicht bekannt (nicht verbunden)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="57"/>
        <source>&lt;b&gt;Edited&lt;/b&gt;: not applied yet (highlighted)</source>
        <translation>&lt;b&gt;Bearbeitet&lt;/b&gt;: noch nicht angewandt (hervorgehoben)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="60"/>
        <source>The device runs these gains with a reference path: Apply runs them without it</source>
        <translation>Das Gerät arbeitet mit diesen Parametern und einem Referenzpfad: Übertragen führt sie ohne ihn aus</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="64"/>
        <source>The device runs these gains without this reference path: Apply sends it (highlighted)</source>
        <translation>Das Gerät arbeitet mit diesen Parametern ohne diesen Referenzpfad: Übertragen sendet ihn (hervorgehoben)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="67"/>
        <source>The device runs these gains and this reference path</source>
        <translation>Das Gerät arbeitet mit diesen Parametern und diesem Referenzpfad</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="69"/>
        <source>The device runs these gains</source>
        <translation>Das Gerät läuft mit diesen Verstärkungen</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ExperimentPage</name>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="60"/>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="94"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="95"/>
        <source>Run the experiment on the selected channel (Ctrl+R)</source>
        <translation>Das Experiment auf dem gewählten Kanal ausführen (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="97"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="101"/>
        <source>Run again</source>
        <translation>Erneut</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="102"/>
        <source>Run once more with the parameters of the last run</source>
        <translation>Noch einmal mit den Parametern des letzten Laufs ausführen</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="103"/>
        <source>Defaults</source>
        <translation>Vorgaben</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="103"/>
        <source>The paper&apos;s values</source>
        <translation>Die Werte des Artikels</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="115"/>
        <source>Idle</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="144"/>
        <source>Live data of this run</source>
        <translation>Live-Daten dieses Laufs</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="132"/>
        <source>device time [s]</source>
        <translation>Gerätezeit [s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="98"/>
        <source>Stop the run; the channel goes to 0 V in open loop and the data so far is kept (Ctrl+.)</source>
        <translation>Den Lauf anhalten; der Kanal geht auf 0 V im offenen Regelkreis, die bisherigen Daten bleiben erhalten (Ctrl+.)</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="82"/>
        <source>Paper&apos;s gains</source>
        <translation>Verstärkungen des Artikels</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="83"/>
        <source>The paper&apos;s experiment: Kp 0.25, Ki 0.005, Kd 1, N 100, no reference path, no inverse (the other fields stay as they are)</source>
        <translation>Das Experiment des Artikels: Kp 0.25, Ki 0.005, Kd 1, N 100, kein Führungspfad, keine Inverse (die übrigen Felder bleiben, wie sie sind)</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="132"/>
        <source>displacement [nm]</source>
        <translation>Auslenkung [nm]</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="132"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="132"/>
        <source>nm</source>
        <translation>nm</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="134"/>
        <source>output [V]</source>
        <translation>Ausgang [V]</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="135"/>
        <source>displacement</source>
        <translation>Auslenkung</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="137"/>
        <source>output</source>
        <translation>Ausgang</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="145"/>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="192"/>
        <source>Start a run to see its result here; stored runs are on the Session page.</source>
        <translation>Einen Lauf starten, um hier sein Ergebnis zu sehen; gespeicherte Läufe stehen auf der Seite „Sitzung“.</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="200"/>
        <source>Channel &lt;b&gt;%1 (%2)&lt;/b&gt; — choose another in the channel overview</source>
        <translation>Kanal &lt;b&gt;%1 (%2)&lt;/b&gt; — einen anderen in der Kanalübersicht wählen</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="256"/>
        <source>The design channel %1 runs: its gains and reference path, through the PI inverse</source>
        <translation>Der Entwurf, mit dem Kanal %1 arbeitet: seine Verstärkungen und sein Führungspfad, über die PI-Inverse</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="258"/>
        <source>The design channel %1 runs: its gains and reference path</source>
        <translation>Der Entwurf, mit dem Kanal %1 arbeitet: seine Verstärkungen und sein Führungspfad</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="260"/>
        <source>The design channel %1 runs: its gains, through the PI inverse</source>
        <translation>Der Entwurf, mit dem Kanal %1 arbeitet: seine Verstärkungen, über die PI-Inverse</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="261"/>
        <source>The design channel %1 runs: its gains</source>
        <translation>Der Entwurf, mit dem Kanal %1 arbeitet: seine Verstärkungen</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="264"/>
        <source>; predicted with %1 (%2), the model it controls with</source>
        <translation>; vorhergesagt mit %1 (%2), dem Modell, mit dem er regelt</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="281"/>
        <source>The paper&apos;s gains (section IV-C), without a reference path</source>
        <translation>Die Verstärkungen des Artikels (Abschnitt IV-C), ohne Führungspfad</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="296"/>
        <source>Not connected</source>
        <translation>Nicht verbunden</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="297"/>
        <source>This channel is running an experiment</source>
        <translation>Auf diesem Kanal läuft ein Experiment</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="300"/>
        <source>Run on channel %1 (Ctrl+R)</source>
        <translation>Auf Kanal %1 ausführen (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="317"/>
        <source>Running…</source>
        <translation>Läuft…</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="320"/>
        <source>Not started: %1</source>
        <translation>Nicht gestartet: %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="327"/>
        <source>Running on channel %1 (run %2)…</source>
        <translation>Läuft auf Kanal %1 (Lauf %2)…</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="332"/>
        <source>%1 — ETA %2</source>
        <translation>%1 — Restzeit %2</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="360"/>
        <source>Completed: run %1 on channel %2, stored in the session</source>
        <translation>Abgeschlossen: Lauf %1 auf Kanal %2, in der Sitzung gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="370"/>
        <source>Cancelled: %1</source>
        <translation>Abgebrochen: %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="370"/>
        <source>&lt;b&gt;Failed:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Fehlgeschlagen:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="372"/>
        <source> — the channel is left at 0 V in open loop; what was measured is kept in run %1 (%2 samples). &quot;Run again&quot; repeats it with the same parameters.</source>
        <translation> — der Kanal bleibt bei 0 V im offenen Regelkreis; das Gemessene ist in Lauf %1 gespeichert (%2 Abtastwerte). „Erneut“ wiederholt ihn mit denselben Parametern.</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="377"/>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="378"/>
        <source>The run failed: %1</source>
        <translation>Der Lauf ist fehlgeschlagen: %1</translation>
    </message>
</context>
<context>
    <name>piezo::ui::GainEditor</name>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="16"/>
        <source>Gains (codes per count, s)</source>
        <translation>Verstärkungen (Codes je Count, s)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="18"/>
        <source>K&amp;p</source>
        <translation>K&amp;p</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="18"/>
        <source>K&amp;i</source>
        <translation>K&amp;i</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="18"/>
        <source>K&amp;d</source>
        <translation>&amp;Kd</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="19"/>
        <source>&amp;N</source>
        <translation>&amp;N</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="21"/>
        <source>Proportional gain, codes per count</source>
        <translation>Proportionalverstärkung, Codes je Count</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="22"/>
        <source>Integral gain, codes per count and second</source>
        <translation>Integralverstärkung, Codes je Count und Sekunde</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="23"/>
        <source>Derivative gain, codes s per count</source>
        <translation>Differentialverstärkung, Codes s je Count</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="24"/>
        <source>Derivative filter corner, rad/s: D(s) = Kd s / (1 + s/N)</source>
        <translation>Eckfrequenz des Differentialfilters, rad/s: D(s) = Kd s / (1 + s/N)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="37"/>
        <source>%1, logarithmic</source>
        <translation>%1, logarithmisch</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="58"/>
        <source>Advanced</source>
        <translation>Erweitert</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="76"/>
        <source>Setpoint weight of P: kp (b r - y); 1 = the error</source>
        <translation>Sollwertgewicht von P: kp (b r - y); 1 = die Regelabweichung</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="78"/>
        <source>Setpoint weight of D: 1 = the error (the paper&apos;s C(s)), 0 = the derivative of the measurement only (no kick on a setpoint step)</source>
        <translation>Sollwertgewicht von D: 1 = die Regelabweichung (das C(s) des Artikels), 0 = nur die Ableitung der Messgröße (kein Stoß bei einem Sollwertsprung)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="80"/>
        <source>&amp;b (P weight)</source>
        <translation>&amp;b (P-Gewicht)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="81"/>
        <source>&amp;c (D weight)</source>
        <translation>&amp;c (D-Gewicht)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="83"/>
        <source>back-calculation (the device&apos;s)</source>
        <translation>Rückrechnung (die des Geräts)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="85"/>
        <source>clamping (prediction only)</source>
        <translation>Begrenzung (nur Vorhersage)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="86"/>
        <source>none (prediction only)</source>
        <translation>keine (nur Vorhersage)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="88"/>
        <source>The device&apos;s servo integrates with back-calculation; the other choices show what it buys</source>
        <translation>Das Servo des Geräts integriert mit Rückrechnung; die anderen Möglichkeiten zeigen, was sie bringt</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="91"/>
        <source>Anti-&amp;windup</source>
        <translation>Anti-&amp;Windup</translation>
    </message>
</context>
<context>
    <name>piezo::ui::IdentificationPage</name>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="48"/>
        <source>&lt;b&gt;Identification&lt;/b&gt; — TABLE I of the paper (section III-B)</source>
        <translation>&lt;b&gt;Identifikation&lt;/b&gt; — TABELLE I des Artikels (Abschnitt III-B)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="56"/>
        <source>I&amp;dentify</source>
        <translation>Identi&amp;fizieren</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="57"/>
        <source>Fit every structure to the selected range (Ctrl+R)</source>
        <translation>Jede Struktur an den gewählten Bereich anpassen (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="59"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="60"/>
        <source>Stop the fit; the table shown stays (Ctrl+.)</source>
        <translation>Den Fit anhalten; die angezeigte Tabelle bleibt (Ctrl+.)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="184"/>
        <source>%v / %m structures</source>
        <translation>%v / %m Strukturen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="69"/>
        <source>nothing fitted yet</source>
        <translation>noch nichts angepasst</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="97"/>
        <source>cancelling…</source>
        <translation>wird abgebrochen…</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="144"/>
        <source>select a record with at least 10 samples first</source>
        <translation>Zuerst eine Aufzeichnung mit mindestens 10 Abtastwerten wählen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="155"/>
        <source>validation record: %1</source>
        <translation>Validierungsaufzeichnung: %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="178"/>
        <source>%1 fitted (%2 of %3)</source>
        <translation>%1 angepasst (%2 von %3)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="186"/>
        <source>fitting %1 structures to %2 samples…</source>
        <translation>%1 Strukturen werden an %2 Abtastwerte angepasst…</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="206"/>
        <source>identification failed: %1</source>
        <translation>Identifikation fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="218"/>
        <source>cancelled: %1 of the structures were fitted; nothing changed</source>
        <translation>Abgebrochen: %1 der Strukturen wurden angepasst; nichts hat sich geändert</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="227"/>
        <source>%1 structures fitted in %2 s; the window never paused longer than %3 ms</source>
        <translation>%1 Strukturen in %2 s angepasst; das Fenster stand nie länger als %3 ms still</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="259"/>
        <source>%1 is the active model of channel %2</source>
        <translation>%1 ist das aktive Modell von Kanal %2</translation>
    </message>
</context>
<context>
    <name>piezo::ui::LiveView</name>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="41"/>
        <location filename="../ui/plots/live_view.cpp" line="232"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="42"/>
        <source>Freeze the view; the data keep arriving (Space)</source>
        <translation>Die Ansicht einfrieren; die Daten kommen weiter an (Leertaste)</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="46"/>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="50"/>
        <source>10 s</source>
        <translation>10 s</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="50"/>
        <source>30 s</source>
        <translation>30 s</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="51"/>
        <source>1 min</source>
        <translation>1 min</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="51"/>
        <source>2 min</source>
        <translation>2 min</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="52"/>
        <source>5 min</source>
        <translation>5 min</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="52"/>
        <source>10 min</source>
        <translation>10 min</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="56"/>
        <source>Left axis</source>
        <translation>Linke Achse</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="59"/>
        <location filename="../ui/plots/live_view.cpp" line="124"/>
        <location filename="../ui/plots/live_view.cpp" line="249"/>
        <source>displacement [nm]</source>
        <translation>Auslenkung [nm]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="60"/>
        <location filename="../ui/plots/live_view.cpp" line="249"/>
        <source>sensor [counts]</source>
        <translation>Sensor [Counts]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="67"/>
        <location filename="../ui/plots/live_view.cpp" line="195"/>
        <source>Channels</source>
        <translation>Kanäle</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="69"/>
        <source>The channels drawn: the selected one, and any others checked here</source>
        <translation>Die gezeichneten Kanäle: der gewählte und alle hier angehakten</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="73"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="90"/>
        <source>%1 /s</source>
        <translation>%1 /s</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="91"/>
        <location filename="../ui/plots/live_view.cpp" line="202"/>
        <source>Records per second of each live channel (device time)</source>
        <translation>Datensätze pro Sekunde je Live-Kanal (Gerätezeit)</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="110"/>
        <location filename="../ui/plots/live_view.cpp" line="356"/>
        <source>%1 counts   %2 V
t = %3 s</source>
        <translation>%1 Counts   %2 V
t = %3 s</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="123"/>
        <source>device time [s]</source>
        <translation>Gerätezeit [s]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="124"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="124"/>
        <source>nm</source>
        <translation>nm</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="125"/>
        <source>Live displacement and output of the selected channel</source>
        <translation>Live-Auslenkung und -Ausgang des gewählten Kanals</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="128"/>
        <source>output [V]</source>
        <translation>Ausgang [V]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="194"/>
        <source>Channels (%1)</source>
        <translation>Kanäle (%1)</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="200"/>
        <source>limited by the link</source>
        <translation>durch die Verbindung begrenzt</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="218"/>
        <source>%1 min</source>
        <translation>%1 min</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="218"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="232"/>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="266"/>
        <source>%1 displacement</source>
        <translation>%1 Auslenkung</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="269"/>
        <source>%1 output</source>
        <translation>%1 Ausgang</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="297"/>
        <source>Channel %1 (%2)</source>
        <translation>Kanal %1 (%2)</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="356"/>
        <source>%1 nm   %2 V
t = %3 s</source>
        <translation>%1 nm   %2 V
t = %3 s</translation>
    </message>
</context>
<context>
    <name>piezo::ui::LogSlider</name>
    <message>
        <location filename="../ui/widgets/log_slider.cpp" line="25"/>
        <source>%1 … %2 (released: centred on the value)</source>
        <translation>%1 … %2 (beim Loslassen um den Wert zentriert)</translation>
    </message>
</context>
<context>
    <name>piezo::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="422"/>
        <source>PiezoDesk</source>
        <translation>PiezoDesk</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="126"/>
        <source>Connection</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="81"/>
        <source>run %1 %2 %3% %4</source>
        <translation>Lauf %1 %2 %3% %4</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="85"/>
        <source>ETA %1 s</source>
        <translation>noch %1 s</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="91"/>
        <source>completed</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="92"/>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="93"/>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="95"/>
        <source>run %1 %2 %3</source>
        <translation>Lauf %1 %2 %3</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="129"/>
        <source> Controller </source>
        <translation> Controller </translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="132"/>
        <source>sim[?profile=paper&amp;speed=10&amp;seed=1], tcp://HOST[:PORT] or serial:/dev/ttyUSB0[?baud=115200]</source>
        <translation>sim[?profile=paper&amp;speed=10&amp;seed=1], tcp://HOST[:PORT] oder serial:/dev/ttyUSB0[?baud=115200]</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="136"/>
        <location filename="../ui/main_window.cpp" line="485"/>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="164"/>
        <source>The operator&apos;s day, in order; any step can be opened at any time (Ctrl+1 … Ctrl+9, Ctrl+0)</source>
        <translation>Der Tag des Bedieners, der Reihe nach; jeder Schritt lässt sich jederzeit öffnen (Strg+1 … Strg+9, Strg+0)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="219"/>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="240"/>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="249"/>
        <source>Export the result plot…</source>
        <translation>Ergebnisdiagramm exportieren…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="252"/>
        <source>Export this run (CSV + JSON)…</source>
        <translation>Diesen Lauf exportieren (CSV + JSON)…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="255"/>
        <source>No run on this page yet</source>
        <translation>Auf dieser Seite gibt es noch keinen Lauf</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="288"/>
        <source>Channels</source>
        <translation>Kanäle</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="304"/>
        <source>Live view</source>
        <translation>Live-Ansicht</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="328"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="329"/>
        <source>&amp;New session</source>
        <translation>&amp;Neue Sitzung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="334"/>
        <source>&amp;Open session…</source>
        <translation>Sitzung ö&amp;ffnen…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="336"/>
        <source>Open session</source>
        <translation>Sitzung öffnen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="337"/>
        <source>Sessions (*.sqlite *.db);;All files (*)</source>
        <translation>Sitzungen (*.sqlite *.db);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="341"/>
        <source>&amp;Recent sessions</source>
        <translation>&amp;Zuletzt geöffnete Sitzungen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="343"/>
        <source>&amp;Import step record (CSV)…</source>
        <translation>Sprung&amp;aufzeichnung importieren (CSV)…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="345"/>
        <source>Import a step record</source>
        <translation>Eine Sprungaufzeichnung importieren</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="345"/>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV-Dateien (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="351"/>
        <source>Export selected &amp;run…</source>
        <translation>Ausgewählten &amp;Lauf exportieren…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="354"/>
        <source>Select a run on the Session page first</source>
        <translation>Zuerst einen Lauf auf der Seite „Sitzung“ auswählen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="356"/>
        <source>Export &amp;session…</source>
        <translation>&amp;Sitzung exportieren…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="357"/>
        <source>Export &amp;plot…</source>
        <translation>&amp;Diagramm exportieren…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="359"/>
        <source>Session &amp;report (PDF)…</source>
        <translation>Sitzungsbe&amp;richt (PDF)…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="361"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="363"/>
        <source>&amp;Device</source>
        <translation>&amp;Gerät</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="364"/>
        <source>&amp;Connect</source>
        <translation>&amp;Verbinden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="366"/>
        <source>&amp;Disconnect</source>
        <translation>&amp;Trennen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="368"/>
        <source>Controller &amp;address</source>
        <translation>Controller-&amp;Adresse</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="373"/>
        <source>Emergency &amp;stop</source>
        <translation>&amp;Not-Aus</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="375"/>
        <source>&amp;Run</source>
        <translation>&amp;Läufe</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="379"/>
        <source>Start %1</source>
        <translation>%1 starten</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="386"/>
        <source>Cancel every run</source>
        <translation>Alle Läufe abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="388"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="396"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="397"/>
        <source>&amp;About PiezoDesk</source>
        <translation>&amp;Über PiezoDesk</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="399"/>
        <source>PiezoDesk %1 — operator application for nanoscale piezo actuators; user guide: docs/user-guide.md</source>
        <translation>PiezoDesk %1 — Bedienprogramm für nanoskalige Piezoaktoren; Benutzerhandbuch: docs/user-guide.md</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="423"/>
        <source>%1 — PiezoDesk</source>
        <translation>%1 — PiezoDesk</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="424"/>
        <source>session: %1</source>
        <translation>Sitzung: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="522"/>
        <source>This page has no plot to export</source>
        <translation>Diese Seite hat kein Diagramm zum Exportieren</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="530"/>
        <source>Export plot</source>
        <translation>Diagramm exportieren</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="531"/>
        <source>PNG (*.png);;SVG (*.svg);;PDF (*.pdf)</source>
        <translation>PNG (*.png);;SVG (*.svg);;PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="536"/>
        <source>Plot size</source>
        <translation>Diagrammgröße</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="536"/>
        <source>Width x height in mm (96 dpi):</source>
        <translation>Breite x Höhe in mm (96 dpi):</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="545"/>
        <source>plot written to %1 (%2 x %3 mm)</source>
        <translation>Diagramm nach %1 geschrieben (%2 x %3 mm)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="554"/>
        <source>Session report</source>
        <translation>Sitzungsbericht</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="557"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="563"/>
        <source>report written to %1 (%2 pages)</source>
        <translation>Bericht nach %1 geschrieben (%2 Seiten)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="572"/>
        <source>Export the session into a folder</source>
        <translation>Die Sitzung in einen Ordner exportieren</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="578"/>
        <source>session exported: %1 files in %2</source>
        <translation>Sitzung exportiert: %1 Dateien in %2</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="597"/>
        <source>An experiment is running</source>
        <translation>Ein Experiment läuft</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="598"/>
        <source>Closing the window cancels the running experiment; its channel goes to 0 V in open loop and the data measured so far is kept. Close anyway?</source>
        <translation>Das Schließen des Fensters bricht das laufende Experiment ab; sein Kanal geht auf 0 V im offenen Regelkreis, und die bisher gemessenen Daten bleiben erhalten. Trotzdem schließen?</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="292"/>
        <source>Output</source>
        <translation>Ausgang</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="217"/>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="200"/>
        <source>&amp;Online model</source>
        <translation>&amp;Online-Modell</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="201"/>
        <source>Re-identify the active structure on a sliding window of the live record (drift of the stack)</source>
        <translation>Die aktive Struktur auf einem gleitenden Fenster der Live-Aufzeichnung neu identifizieren (Drift des Aktors)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="225"/>
        <source>Initialize</source>
        <translation>Initialisieren</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="226"/>
        <source>Sweep</source>
        <translation>Kennlinie</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="227"/>
        <source>Step test</source>
        <translation>Sprungversuch</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="229"/>
        <source>Identify</source>
        <translation>Identifizieren</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="230"/>
        <source>Verify</source>
        <translation>Verifizieren</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="232"/>
        <source>Tune PID</source>
        <translation>PID einstellen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="233"/>
        <source>Closed loop</source>
        <translation>Regelkreis</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="300"/>
        <source>Events</source>
        <translation>Ereignisse</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="324"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="484"/>
        <source>Disconnected</source>
        <translation>Getrennt</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="489"/>
        <source>Connecting…</source>
        <translation>Verbinde…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="490"/>
        <location filename="../ui/main_window.cpp" line="495"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="494"/>
        <source>Link lost: reconnecting…</source>
        <translation>Verbindung verloren: verbinde neu…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="500"/>
        <source>Connected: %1</source>
        <translation>Verbunden: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="502"/>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="72"/>
        <source>Control: this window</source>
        <translation>Steuerung: dieses Fenster</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="73"/>
        <source>Read-only: another host holds control</source>
        <translation>Nur lesen: ein anderer Rechner hat die Steuerung</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ManipulatorPanel</name>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="54"/>
        <source>Stored positions</source>
        <translation>Gespeicherte Positionen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="55"/>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="96"/>
        <source>Coarse</source>
        <translation>Grob</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="56"/>
        <source>Limits and image</source>
        <translation>Grenzen und Bild</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="64"/>
        <source>M%1 go-to, stage %2 of %3: %4</source>
        <translation>M%1 Anfahrt, Schritt %2 von %3: %4</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="94"/>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="496"/>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="616"/>
        <source>Axis</source>
        <translation>Achse</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="94"/>
        <source>Position (nm)</source>
        <translation>Position (nm)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="94"/>
        <source>Target (nm)</source>
        <translation>Ziel (nm)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="95"/>
        <source>Loop</source>
        <translation>Regelkreis</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="95"/>
        <source>On target</source>
        <translation>Im Ziel</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="95"/>
        <source>Output · travel</source>
        <translation>Ausgang · Weg</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="95"/>
        <source>Jog</source>
        <translation>Tippen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="112"/>
        <source>channel %1 (%2)</source>
        <translation>Kanal %1 (%2)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="123"/>
        <source>nm</source>
        <translation>nm</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="126"/>
        <source>Target in nm; Enter (or Go) moves the axis along its trajectory</source>
        <translation>Ziel in nm; Eingabe (oder Los) fährt die Achse entlang ihrer Trajektorie</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="128"/>
        <source>Go</source>
        <translation>Los</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="137"/>
        <source>open: volts; closed: the design the controller runs (Tune PID); open, PI inverse: positions open loop through the PI model (Verify)</source>
        <translation>offen: Volt; geschlossen: der Entwurf des Controllers (PID abstimmen); offen, PI-Inverse: positioniert offen über das PI-Modell (Verifizieren)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="158"/>
        <source>Jog %1 down by the jog step</source>
        <translation>%1 um den Tippschritt verringern</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="159"/>
        <source>Jog %1 up by the jog step</source>
        <translation>%1 um den Tippschritt erhöhen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="163"/>
        <source>The coarse axis&apos;s step count since zeroed and its estimate (count × the nominal step length): open loop</source>
        <translation>Schrittzahl der Grobachse seit dem Nullen und ihre Schätzung (Zahl × nominale Schrittlänge): offen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="184"/>
        <source>Go X, Y, Z</source>
        <translation>Los X, Y, Z</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="185"/>
        <source>Moves the three axes to their targets along one straight line (an empty target: that axis stays)</source>
        <translation>Fährt die drei Achsen auf einer Geraden zu ihren Zielen (leeres Ziel: die Achse bleibt)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="187"/>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="514"/>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="188"/>
        <source>Cancel: the three axes decelerate and hold, a go-to and the coarse runs of this manipulator stop</source>
        <translation>Abbrechen: die drei Achsen bremsen und halten, eine Anfahrt und die Grobläufe dieses Manipulators stoppen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="193"/>
        <source>Jog step</source>
        <translation>Tippschritt</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="199"/>
        <source>%1 nm</source>
        <translation>%1 nm</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="208"/>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="210"/>
        <source>The SEM image&apos;s rotation of this manipulator: the arrow keys and the top view work in the image&apos;s frame</source>
        <translation>Drehung des REM-Bildes für diesen Manipulator: Pfeiltasten und Draufsicht arbeiten im Bildrahmen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="254"/>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="278"/>
        <source>M%1 %2: the target &apos;%3&apos; is not a number of nm</source>
        <translation>M%1 %2: das Ziel „%3“ ist keine Zahl in nm</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="265"/>
        <source>M%1 %2: moving to %3 nm</source>
        <translation>M%1 %2: fährt auf %3 nm</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="286"/>
        <source>M%1: moving to (%2, %3, %4) nm</source>
        <translation>M%1: fährt nach (%2, %3, %4) nm</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="344"/>
        <source>open loop: no on-target test</source>
        <translation>offen: keine Zielprüfung</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="345"/>
        <source>on target</source>
        <translation>im Ziel</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="346"/>
        <source>moving</source>
        <translation>fährt</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="347"/>
        <source>not on target</source>
        <translation>nicht im Ziel</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="373"/>
        <source>name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="374"/>
        <source>Save current as</source>
        <translation>Aktuelle speichern als</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="375"/>
        <source>Go to</source>
        <translation>Anfahren</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="376"/>
        <source>Safe order: Z retracts first, then X and Y, then Z to the position</source>
        <translation>Sichere Reihenfolge: zuerst Z zurückziehen, dann X und Y, dann Z zur Position</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="377"/>
        <source>Rename</source>
        <translation>Umbenennen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="378"/>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="389"/>
        <source>Retract Z first by</source>
        <translation>Z zuerst zurückziehen um</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="394"/>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="628"/>
        <source> nm</source>
        <translation> nm</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="418"/>
        <source>M%1: type a name for the position first</source>
        <translation>M%1: geben Sie zuerst einen Namen für die Position ein</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="421"/>
        <source>M%1: position &apos;%2&apos; stored</source>
        <translation>M%1: Position „%2“ gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="427"/>
        <source>M%1: select a position to rename</source>
        <translation>M%1: wählen Sie eine Position zum Umbenennen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="436"/>
        <source>M%1: select a position to delete</source>
        <translation>M%1: wählen Sie eine Position zum Löschen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="452"/>
        <source>%1  (%2, %3, %4) µm</source>
        <translation>%1  (%2, %3, %4) µm</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="465"/>
        <source>Select a position: the order Go to runs is shown here.</source>
        <translation>Wählen Sie eine Position: die Reihenfolge von Anfahren steht hier.</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="475"/>
        <source>Go to &apos;%1&apos; runs: %2</source>
        <translation>Anfahren „%1“: %2</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="482"/>
        <source>M%1: select a position to go to</source>
        <translation>M%1: wählen Sie eine Position zum Anfahren</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="496"/>
        <source>Steps</source>
        <translation>Schritte</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="497"/>
        <source>Frequency</source>
        <translation>Frequenz</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="497"/>
        <source>Amplitude</source>
        <translation>Amplitude</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="497"/>
        <source>nm / step</source>
        <translation>nm / Schritt</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="515"/>
        <source>Step the coarse axis backward by the number of steps</source>
        <translation>Grobachse um die Schrittzahl rückwärts bewegen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="516"/>
        <source>Step the coarse axis forward by the number of steps</source>
        <translation>Grobachse um die Schrittzahl vorwärts bewegen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="525"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="529"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="535"/>
        <source>The nominal step length of the estimate: calibrate it from a run (N steps moved the tool D µm in the image: D × 1000 / N)</source>
        <translation>Nominale Schrittlänge der Schätzung: aus einem Lauf kalibrieren (N Schritte bewegten das Werkzeug im Bild um D µm: D × 1000 / N)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="556"/>
        <source>Open loop: the controller times and counts the steps; nothing measures the slider. The estimate is the count times the step length.</source>
        <translation>Offen: der Controller taktet und zählt die Schritte; nichts misst den Schlitten. Die Schätzung ist Zahl mal Schrittlänge.</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="568"/>
        <source>M%1 coarse %2: %3</source>
        <translation>M%1 grob %2: %3</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="570"/>
        <source>M%1 coarse %2: %3 steps</source>
        <translation>M%1 grob %2: %3 Schritte</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="603"/>
        <source>%1 steps ≈ %2 µm%3</source>
        <translation>%1 Schritte ≈ %2 µm%3</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="606"/>
        <source> …</source>
        <translation> …</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="617"/>
        <source>Lower limit</source>
        <translation>Untere Grenze</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="618"/>
        <source>Upper limit</source>
        <translation>Obere Grenze</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="635"/>
        <source>Send limits to the controller</source>
        <translation>Grenzen an den Controller senden</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="636"/>
        <source>The controller refuses a move, a step or an open-loop output beyond them (±1000000 nm: none)</source>
        <translation>Der Controller lehnt Bewegungen, Sprünge oder offene Ausgaben jenseits davon ab (±1000000 nm: keine)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="639"/>
        <source>Image rotation</source>
        <translation>Bilddrehung</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="653"/>
        <source>M%1: limits sent</source>
        <translation>M%1: Grenzen gesendet</translation>
    </message>
</context>
<context>
    <name>piezo::ui::MetricsTable</name>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="30"/>
        <source>Predicted and measured figures</source>
        <translation>Vorhergesagte und gemessene Kennwerte</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="31"/>
        <source>Predicted</source>
        <translation>Prognose</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="31"/>
        <source>Baseline</source>
        <translation>Vergleich</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="31"/>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="79"/>
        <source>Measured</source>
        <translation>Messung</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="32"/>
        <source>Rise 10-90%</source>
        <translation>Anstieg 10-90%</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="32"/>
        <source>Overshoot</source>
        <translation>Überschwingen</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="32"/>
        <source>Undershoot</source>
        <translation>Unterschwingen</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="33"/>
        <source>Settling 2%</source>
        <translation>Einschwingen 2%</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="33"/>
        <source>IAE</source>
        <translation>IAE</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="33"/>
        <source>Peak u</source>
        <translation>Spitzenwert u</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="33"/>
        <source>Gain margin</source>
        <translation>Amplitudenres.</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="34"/>
        <source>Phase margin</source>
        <translation>Phasenreserve</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="34"/>
        <source>Ms</source>
        <translation>Ms</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="34"/>
        <source>Stable</source>
        <translation>Stabil</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="57"/>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="60"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="58"/>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="59"/>
        <source>%</source>
        <translation>%</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="66"/>
        <source>sat. %1 s</source>
        <translation>Sätt. %1 s</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="71"/>
        <source>dB</source>
        <translation>dB</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="72"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="74"/>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="74"/>
        <source>NO</source>
        <translation>NEIN</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="78"/>
        <source>Trial %1</source>
        <translation>Versuch %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="92"/>
        <source>at 0 and at 65535 codes</source>
        <translation>bei 0 und bei 65535 Codes</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="93"/>
        <source>at 65535 codes</source>
        <translation>bei 65535 Codes</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="94"/>
        <source>at 0 codes</source>
        <translation>bei 0 Codes</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="95"/>
        <source>in the slew limit</source>
        <translation>in der Anstiegsbegrenzung</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="96"/>
        <source>saturates %1 from %2 s to %3 s (%4 s in all)</source>
        <translation>sättigt %1 von %2 s bis %3 s (insgesamt %4 s)</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ModelBox</name>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="18"/>
        <source>Model (DAC codes → sensor counts)</source>
        <translation>Modell (DAC-Codes → Sensor-Counts)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="30"/>
        <source>NUM/DEN[:DELAY], coefficients highest power of s first, e.g. -0.024,5.7117e-4/1,0.0277,4.3183e-4 (Enter uses it)</source>
        <translation>NUM/DEN[:DELAY], Koeffizienten mit der höchsten Potenz von s zuerst, z. B. -0.024,5.7117e-4/1,0.0277,4.3183e-4 (Enter übernimmt)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="32"/>
        <source>Model as NUM/DEN</source>
        <translation>Modell als NUM/DEN</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="33"/>
        <source>G(&amp;s)</source>
        <translation>G(&amp;s)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="35"/>
        <source>Active model</source>
        <translation>Aktives Modell</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="36"/>
        <source>The channel&apos;s model chosen on the identification page</source>
        <translation>Das auf der Identifikationsseite gewählte Modell des Kanals</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="37"/>
        <source>Eq. (1)</source>
        <translation>Gl. (1)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="37"/>
        <source>The paper&apos;s identified model, eq. (1)</source>
        <translation>Das identifizierte Modell des Artikels, Gl. (1)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="45"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="47"/>
        <source>The sample time the prediction&apos;s discrete PID runs at (the paper&apos;s 10 ms; the virtual PC/104&apos;s servo runs at 1 ms, which changes the figures of eq. (1)&apos;s slow loop by less than 1%)</source>
        <translation>Die Abtastzeit des diskreten PID-Reglers der Vorhersage (10 ms im Artikel; das Servo des virtuellen PC/104 läuft mit 1 ms, was die Kennwerte des langsamen Regelkreises von Gl. (1) um weniger als 1% ändert)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="50"/>
        <source>Sample &amp;time</source>
        <translation>Abtas&amp;tzeit</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="56"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="58"/>
        <source>The output before the step: with 0-150 V it sets how far the PID can push up and down (the device&apos;s output limits)</source>
        <translation>Der Ausgang vor dem Sprung: mit 0-150 V legt er fest, wie weit der PID-Regler nach oben und unten stellen kann (die Ausgangsgrenzen des Geräts)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="60"/>
        <source>Rest &amp;output</source>
        <translation>&amp;Ruheausgang</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="61"/>
        <source>Run through the PI inverse</source>
        <translation>Durch die PI-Inverse fahren</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="64"/>
        <source>Apply and the closed-loop step with the controller&apos;s hysteresis inverse on (the PI model of the session&apos;s last up-down sweep; Apply switches it on or off with the design); the model should then come from a step test through it</source>
        <translation>Anwenden und der Schritt im geschlossenen Regelkreis mit eingeschalteter Hysterese-Inversen des Controllers (das PI-Modell des letzten Auf-Ab-Durchlaufs der Sitzung; Anwenden schaltet sie mit dem Entwurf ein oder aus); das Modell sollte dann aus einem Sprungtest über sie stammen</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="72"/>
        <source> nm</source>
        <translation> nm</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="73"/>
        <source>The setpoint step predicted and run by &quot;Run closed-loop step&quot;</source>
        <translation>Der Sollwertsprung, der vorhergesagt und von „Regelkreis-Sprung fahren“ gefahren wird</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="74"/>
        <source>Ste&amp;p</source>
        <translation>Spr&amp;ung</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="80"/>
        <source>model: %1</source>
        <translation>Modell: %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="82"/>
        <source>model: it must have fewer zeros than poles</source>
        <translation>Modell: Es muss weniger Nullstellen als Pole haben</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="93"/>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2&lt;br&gt;DC gain %3 counts/code</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;: %2&lt;br&gt;Gleichverstärkung %3 Counts/Code</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ModelPlots</name>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="53"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="73"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="76"/>
        <source>time from the record&apos;s start [s]</source>
        <translation>Zeit ab Beginn der Aufzeichnung [s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="53"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="73"/>
        <source>y [counts]</source>
        <translation>y [Counts]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="53"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="73"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="76"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="83"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="53"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="73"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="77"/>
        <source>counts</source>
        <translation>Counts</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="54"/>
        <source>Record: input and output</source>
        <translation>Aufzeichnung: Eingang und Ausgang</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="56"/>
        <source>u [codes]</source>
        <translation>u [Codes]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="57"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="58"/>
        <source>u</source>
        <translation>u</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="71"/>
        <source>Data (drag to select)</source>
        <translation>Daten (zum Auswählen ziehen)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="74"/>
        <source>Measured and model output</source>
        <translation>Gemessener und Modellausgang</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="75"/>
        <source>Model output</source>
        <translation>Modellausgang</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="76"/>
        <source>y - ŷ [counts]</source>
        <translation>y - ŷ [Counts]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="78"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="79"/>
        <source>Residuals</source>
        <translation>Residuen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="80"/>
        <source>real [1/s]</source>
        <translation>Realteil [1/s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="80"/>
        <source>imaginary [1/s]</source>
        <translation>Imaginärteil [1/s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="80"/>
        <source>1/s</source>
        <translation>1/s</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="81"/>
        <source>Poles and zeros</source>
        <translation>Pole und Nullstellen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="82"/>
        <source>Pole-zero</source>
        <translation>Pol-Nullstellen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="83"/>
        <source>time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="83"/>
        <source>counts per code</source>
        <translation>Counts je Code</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="83"/>
        <source>counts/code</source>
        <translation>Counts/Code</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="84"/>
        <source>Step responses of the models</source>
        <translation>Sprungantworten der Modelle</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="85"/>
        <source>Step</source>
        <translation>Sprungantwort</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="89"/>
        <source>|G| [dB]</source>
        <translation>|G| [dB]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="89"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="90"/>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="89"/>
        <source>dB</source>
        <translation>dB</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="90"/>
        <source>frequency [rad/s]</source>
        <translation>Frequenz [rad/s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="90"/>
        <source>phase [°]</source>
        <translation>Phase [°]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="90"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="96"/>
        <source>Bode magnitude</source>
        <translation>Bode-Diagramm: Betrag</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="97"/>
        <source>Bode phase</source>
        <translation>Bode-Diagramm: Phase</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="98"/>
        <source>Bode</source>
        <translation>Bode-Diagramm</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="144"/>
        <source>measured</source>
        <translation>gemessen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="165"/>
        <source>%1 poles</source>
        <translation>%1 Pole</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="168"/>
        <source>%1 zeros</source>
        <translation>%1 Nullstellen</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ModelTableModel</name>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="75"/>
        <source>The estimated initial state&apos;s free response leaves twice the span of the record: it cancels the level, so this gain says nothing about the stack and the model is never recommended (identified with the initial condition &apos;estimate&apos;; &apos;auto&apos; does not keep such a state).</source>
        <translation>Die freie Antwort des geschätzten Anfangszustands verlässt die doppelte Spannweite des Datensatzes: Sie hebt den Pegel auf, daher sagt diese Verstärkung nichts über den Stapel aus, und das Modell wird nie empfohlen (identifiziert mit der Anfangsbedingung „estimate“; „auto“ behält einen solchen Zustand nicht).</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="124"/>
        <source>%1 ★</source>
        <translation>%1 ★</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="129"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="129"/>
        <location filename="../ui/models/model_table_model.cpp" line="147"/>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="147"/>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="160"/>
        <source>100 (1 - |y - ŷ| / |y - mean y|) on the estimation record (NRMSE, as MATLAB&apos;s compare); the recommendation uses it</source>
        <translation>100 (1 - |y - ŷ| / |y - ȳ|) auf der Schätzaufzeichnung (NRMSE, wie MATLABs compare); die Empfehlung beruht darauf</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="164"/>
        <source>Coefficient of determination R² = 100 (1 - |y - ŷ|² / |y - mean y|²) on the estimation record: the paper&apos;s fitting rate, as far as its numbers show. 1 - R² = (1 - fit)²</source>
        <translation>Bestimmtheitsmaß R² = 100 (1 - |y - ŷ|² / |y - ȳ|²) auf der Schätzaufzeichnung: die „Fitting Rate“ des Artikels, soweit seine Zahlen es zeigen. 1 - R² = (1 - Fit)²</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="169"/>
        <source>The fit on the second (validation) record</source>
        <translation>Der Fit auf der zweiten (Validierungs-)Aufzeichnung</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="171"/>
        <source>R² on the second (validation) record</source>
        <translation>R² auf der zweiten (Validierungs-)Aufzeichnung</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="173"/>
        <source>Mean squared simulation error, counts²</source>
        <translation>Mittlerer quadratischer Simulationsfehler, Counts²</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="175"/>
        <source>Akaike&apos;s final prediction error</source>
        <translation>Akaikes endgültiger Vorhersagefehler (FPE)</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="177"/>
        <source>Steady-state gain, counts per DAC code</source>
        <translation>Stationäre Verstärkung, Counts je DAC-Code</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="183"/>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="184"/>
        <source>Structure</source>
        <translation>Struktur</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="185"/>
        <source>G(s)</source>
        <translation>G(s)</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="186"/>
        <source>Delay</source>
        <translation>Totzeit</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="187"/>
        <source>Fit %</source>
        <translation>Fit %</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="188"/>
        <source>R² %</source>
        <translation>R² %</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="189"/>
        <source>Valid. fit %</source>
        <translation>Valid.-Fit %</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="190"/>
        <source>Valid. R² %</source>
        <translation>Valid.-R² %</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="191"/>
        <source>MSE</source>
        <translation>MSE</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="192"/>
        <source>FPE</source>
        <translation>FPE</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="193"/>
        <source>AIC</source>
        <translation>AIC</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="194"/>
        <source>BIC</source>
        <translation>BIC</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="195"/>
        <source>Stable</source>
        <translation>Stabil</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="196"/>
        <source>DC gain</source>
        <translation>Gleichverstärkung</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ModelTablePane</name>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="35"/>
        <source>Identified models</source>
        <translation>Identifizierte Modelle</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="69"/>
        <source>Cop&amp;y</source>
        <translation>&amp;Kopieren</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="71"/>
        <source>As text (TABLE I layout)</source>
        <translation>Als Text (Layout von TABELLE I)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="72"/>
        <source>As CSV</source>
        <translation>Als CSV</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="74"/>
        <source>E&amp;xport…</source>
        <translation>E&amp;xportieren…</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="75"/>
        <source>The table as CSV or as JSON in piezoctl identify&apos;s schema</source>
        <translation>Die Tabelle als CSV oder als JSON im Schema von piezoctl identify</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="76"/>
        <source>&amp;Use for control</source>
        <translation>Für die Regelung ver&amp;wenden</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="77"/>
        <source>Make the selected (else the recommended) model the channel&apos;s active model and open the tuning page</source>
        <translation>Das gewählte (sonst das empfohlene) Modell zum aktiven Modell des Kanals machen und die Einstellseite öffnen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="99"/>
        <source>&lt;b&gt;Recommended: %1&lt;/b&gt; (fit %2%, R² %3%) — %4</source>
        <translation>&lt;b&gt;Empfohlen: %1&lt;/b&gt; (Fit %2%, R² %3%) — %4</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="109"/>
        <source>&lt;b&gt;No recommendation&lt;/b&gt;: %1</source>
        <translation>&lt;b&gt;Keine Empfehlung&lt;/b&gt;: %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="156"/>
        <source>The table is on the clipboard as CSV</source>
        <translation>Die Tabelle liegt als CSV in der Zwischenablage</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="157"/>
        <source>The table is on the clipboard as text</source>
        <translation>Die Tabelle liegt als Text in der Zwischenablage</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="164"/>
        <source>Export the identification table</source>
        <translation>Die Identifikationstabelle exportieren</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="165"/>
        <source>JSON (piezoctl identify schema) (*.json);;CSV (*.csv)</source>
        <translation>JSON (Schema von piezoctl identify) (*.json);;CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="173"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="174"/>
        <source>The table was written to %1</source>
        <translation>Die Tabelle wurde nach %1 geschrieben</translation>
    </message>
</context>
<context>
    <name>piezo::ui::OnlineModelPanel</name>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="47"/>
        <source>&lt;b&gt;Online model&lt;/b&gt;: the active structure re-identified on a sliding window of the live record</source>
        <translation>&lt;b&gt;Online-Modell&lt;/b&gt;: die aktive Struktur, auf einem gleitenden Fenster der Live-Aufzeichnung neu identifiziert</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="57"/>
        <source>The structure fitted (the active model&apos;s, when there is one)</source>
        <translation>Die angepasste Struktur (die des aktiven Modells, wenn es eines gibt)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="58"/>
        <source>Device time of data in each fit</source>
        <translation>Gerätezeit der Daten in jedem Fit</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="59"/>
        <source>Device time between fits</source>
        <translation>Gerätezeit zwischen zwei Fits</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="60"/>
        <location filename="../ui/widgets/online_model_panel.cpp" line="310"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="62"/>
        <source>Structure</source>
        <translation>Struktur</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="65"/>
        <source>Window</source>
        <translation>Fenster</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="67"/>
        <source>Every</source>
        <translation>Alle</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="70"/>
        <source>Staircase</source>
        <translation>Treppe</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="71"/>
        <source>Sine</source>
        <translation>Sinus</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="73"/>
        <source>A staircase up and down (DC gain and poles stay identifiable); a sine fixes the response at its frequency only</source>
        <translation>Eine Treppe auf und ab (Gleichverstärkung und Pole bleiben identifizierbar); ein Sinus legt die Antwort nur bei seiner Frequenz fest</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="81"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="83"/>
        <source>The excitation&apos;s lowest output</source>
        <translation>Der niedrigste Ausgang der Anregung</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="84"/>
        <source>The excitation&apos;s highest output</source>
        <translation>Der höchste Ausgang der Anregung</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="85"/>
        <source>One staircase cycle or one sine period</source>
        <translation>Ein Treppenzyklus oder eine Sinusperiode</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="89"/>
        <source> cycles</source>
        <translation> Zyklen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="90"/>
        <source>Cycles of the excitation</source>
        <translation>Zyklen der Anregung</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="91"/>
        <location filename="../ui/widgets/online_model_panel.cpp" line="317"/>
        <source>Excite</source>
        <translation>Anregen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="93"/>
        <source>Excitation</source>
        <translation>Anregung</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="99"/>
        <source>From, to</source>
        <translation>Von, bis</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="104"/>
        <source>Period</source>
        <translation>Periode</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="111"/>
        <source>Not running</source>
        <translation>Läuft nicht</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="115"/>
        <source>Use this model</source>
        <translation>Dieses Modell verwenden</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="116"/>
        <source>Make the latest fit the channel&apos;s active model and open the tuning page</source>
        <translation>Den neuesten Fit zum aktiven Modell des Kanals machen und die Einstellseite öffnen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="130"/>
        <source>fit, R² [%]</source>
        <translation>Fit, R² [%]</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="129"/>
        <source>Online model: fit, R² and DC gain over time</source>
        <translation>Online-Modell: Fit, R² und Gleichverstärkung über der Zeit</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="262"/>
        <source>t = %1 s: fit %2 %, R² %3 %, DC gain %4 counts/code, slowest pole %5%6%7i 1/s</source>
        <translation>t = %1 s: Fit %2 %, R² %3 %, Gleichverstärkung %4 Counts/Code, langsamster Pol %5%6%7i 1/s</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="130"/>
        <location filename="../ui/widgets/online_model_panel.cpp" line="142"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="130"/>
        <source>%</source>
        <translation>%</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="132"/>
        <location filename="../ui/widgets/online_model_panel.cpp" line="139"/>
        <source>DC gain</source>
        <translation>Gleichverstärkung</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="137"/>
        <source>fit %</source>
        <translation>Fit %</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="138"/>
        <source>R² %</source>
        <translation>R² %</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="129"/>
        <location filename="../ui/widgets/online_model_panel.cpp" line="141"/>
        <source>device time [s]</source>
        <translation>Gerätezeit [s]</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="142"/>
        <source>Re p [1/s]</source>
        <translation>Re p [1/s]</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="142"/>
        <source>1/s</source>
        <translation>1/s</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="141"/>
        <source>Online model: the dominant pole over time</source>
        <translation>Online-Modell: der dominante Pol über der Zeit</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="144"/>
        <source>Re p</source>
        <translation>Re p</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="169"/>
        <source>%1 (online)</source>
        <translation>%1 (online)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="171"/>
        <source>the live record %1-%2 s</source>
        <translation>die Live-Aufzeichnung %1-%2 s</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="182"/>
        <source>window skipped: %1</source>
        <translation>Fenster übersprungen: %1</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="204"/>
        <source>structure: %1</source>
        <translation>Struktur: %1</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="225"/>
        <source>following channel %1: the first fit after %2 s of data</source>
        <translation>Kanal %1 wird verfolgt: der erste Fit nach %2 s Daten</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="234"/>
        <source>stopped</source>
        <translation>angehalten</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="253"/>
        <source>The window holds %1 of the active model&apos;s slowest time constant (%2 s); three or more pin its DC gain and poles</source>
        <translation>Das Fenster umfasst %1 der langsamsten Zeitkonstante des aktiven Modells (%2 s); drei oder mehr legen seine Gleichverstärkung und Pole fest</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="274"/>
        <source>The window holds %1 of this fit&apos;s slowest time constant: its DC gain is extrapolated past the record; do not use it for control</source>
        <translation>Das Fenster umfasst %1 der langsamsten Zeitkonstante dieses Fits: seine Gleichverstärkung ist über die Aufzeichnung hinaus extrapoliert; nicht für die Regelung verwenden</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="279"/>
        <source>This fit&apos;s estimated initial state leaves twice the span of the window&apos;s readings: it cancels the level, so its DC gain says nothing about the stack; do not use it for control</source>
        <translation>Der geschätzte Anfangszustand dieses Fits verlässt die doppelte Spanne der Messwerte des Fensters: er hebt den Pegel auf, seine Gleichverstärkung sagt also nichts über den Stapel; nicht für die Regelung verwenden</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="310"/>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="317"/>
        <source>Stop excitation</source>
        <translation>Anregung stoppen</translation>
    </message>
</context>
<context>
    <name>piezo::ui::OutputPanel</name>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="31"/>
        <source>STOP  (all to 0 V)</source>
        <translation>STOPP  (alle auf 0 V)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="32"/>
        <source>Emergency stop: every channel to open loop and 0 V at its slew limit (Esc)</source>
        <translation>Not-Aus: jeder Kanal in den offenen Regelkreis und mit seiner Anstiegsbegrenzung auf 0 V (Esc)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="45"/>
        <location filename="../ui/widgets/output_panel.cpp" line="90"/>
        <source>Output</source>
        <translation>Ausgang</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="51"/>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="57"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="59"/>
        <source>0-150 V; the DAC resolves 2.29 mV</source>
        <translation>0-150 V; der DAC löst 2.29 mV auf</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="60"/>
        <source>Voltage</source>
        <translation>Spannung</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="62"/>
        <source>Apply</source>
        <translation>Anwenden</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="64"/>
        <source>0 V</source>
        <translation>0 V</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="69"/>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="89"/>
        <source>Displacement</source>
        <translation>Auslenkung</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="91"/>
        <source>Device time</source>
        <translation>Gerätezeit</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ParameterForm</name>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="28"/>
        <source>updown</source>
        <translation>auf und ab</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="29"/>
        <source>up</source>
        <translation>aufwärts</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="30"/>
        <source>down</source>
        <translation>abwärts</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="31"/>
        <source>step</source>
        <translation>Sprung</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="32"/>
        <source>triangle</source>
        <translation>Dreieck</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="33"/>
        <source>sine</source>
        <translation>Sinus</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="34"/>
        <source>poly</source>
        <translation>Polynom</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="35"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="36"/>
        <source>pi</source>
        <translation>PI</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="37"/>
        <source>ascending</source>
        <translation>aufsteigend</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="38"/>
        <source>alternate</source>
        <translation>abwechselnd</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="39"/>
        <source>counts</source>
        <translation>Counts</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="40"/>
        <source>counts/code</source>
        <translation>Counts/Code</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="41"/>
        <source>codes/count</source>
        <translation>Codes/Count</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="42"/>
        <source>codes/(count s)</source>
        <translation>Codes/(Count s)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="43"/>
        <source>codes s/count</source>
        <translation>Codes s/Count</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="44"/>
        <source>points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="68"/>
        <source>
Range %1 .. %2 %3</source>
        <translation>
Bereich %1 .. %2 %3</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="73"/>
        <source>
Default %1 %2</source>
        <translation>
Vorgabe %1 %2</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="86"/>
        <source>(none)</source>
        <translation>(keiner)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="101"/>
        <source>Choose a file</source>
        <translation>Eine Datei wählen</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="105"/>
        <source>Model file</source>
        <translation>Modelldatei</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="105"/>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
</context>
<context>
    <name>piezo::ui::PositionPage</name>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="67"/>
        <source>Re-apply the session&apos;s designs</source>
        <translation>Entwürfe der Sitzung erneut anwenden</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="78"/>
        <source>M%1</source>
        <translation>M%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="96"/>
        <source>Top view</source>
        <translation>Draufsicht</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="107"/>
        <source>Arrow keys jog X/Y in the image frame, Page Up/Down jog Z, Shift ×10, on the selected manipulator; off: the keys do nothing here</source>
        <translation>Pfeiltasten tippen X/Y im Bildrahmen, Bild auf/ab tippen Z, Umschalt ×10, am gewählten Manipulator; aus: die Tasten tun hier nichts</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="111"/>
        <source>Kept by the controller</source>
        <translation>Im Controller gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="114"/>
        <source>Save to controller</source>
        <translation>Im Controller speichern</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="115"/>
        <source>*SAV 0: every channel&apos;s design, PI model, velocity, on-target test, limits and coarse drive; recalled at the controller&apos;s start</source>
        <translation>*SAV 0: Entwurf, PI-Modell, Geschwindigkeit, Zielprüfung, Grenzen und Grobantrieb jedes Kanals; beim Start des Controllers wieder geladen</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="117"/>
        <source>Not read yet</source>
        <translation>Noch nicht gelesen</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="131"/>
        <source>Keyboard jog: ON (arrows, Page Up/Down)</source>
        <translation>Tastatur-Tippen: EIN (Pfeile, Bild auf/ab)</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="132"/>
        <source>Keyboard jog: off</source>
        <translation>Tastatur-Tippen: aus</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="146"/>
        <source>Keyboard jog on: the arrow keys and Page Up/Down move M%1</source>
        <translation>Tastatur-Tippen ein: Pfeiltasten und Bild auf/ab bewegen M%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="148"/>
        <source>Keyboard jog off</source>
        <translation>Tastatur-Tippen aus</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="159"/>
        <source>Saved to register 0 at %1: the controller recalls it when it starts</source>
        <translation>Um %1 in Register 0 gespeichert: der Controller lädt es beim Start</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="162"/>
        <source>The controller saved its settings (*SAV 0)</source>
        <translation>Der Controller hat seine Einstellungen gespeichert (*SAV 0)</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="163"/>
        <source>The controller did not save its settings: %1</source>
        <translation>Der Controller hat seine Einstellungen nicht gespeichert: %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="180"/>
        <source>Channel %1: not re-applied: %2</source>
        <translation>Kanal %1: nicht erneut angewendet: %2</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="195"/>
        <source>EMERGENCY STOP: every loop opens and every output ramps to 0 V at its slew limit; the positions above show where each axis is</source>
        <translation>NOT-HALT: jeder Regelkreis öffnet, jeder Ausgang fährt mit seiner Anstiegsgrenze auf 0 V; die Positionen oben zeigen, wo jede Achse steht</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="258"/>
        <source>Read %1: no channel runs a design</source>
        <translation>Gelesen %1: kein Kanal hat einen Entwurf</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="260"/>
        <source>Read %1: designs on channels %2</source>
        <translation>Gelesen %1: Entwürfe auf den Kanälen %2</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="267"/>
        <source>The controller runs no design on channel(s) %1, which this session applied: it started without a saved state. Re-apply them, then Save to controller to keep them.</source>
        <translation>Der Controller hat auf Kanal/Kanälen %1 keinen Entwurf, obwohl diese Sitzung einen angewendet hat: er startete ohne gespeicherten Zustand. Wenden Sie sie erneut an und speichern Sie sie dann im Controller.</translation>
    </message>
</context>
<context>
    <name>piezo::ui::PredictionPlots</name>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="61"/>
        <source>y [counts]</source>
        <translation>y [Counts]</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="62"/>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="65"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="62"/>
        <source>counts</source>
        <translation>Counts</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="61"/>
        <source>Predicted closed-loop step response</source>
        <translation>Vorhergesagte Sprungantwort des Regelkreises</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="64"/>
        <source>time from the step [s]</source>
        <translation>Zeit ab dem Sprung [s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="65"/>
        <source>u [codes]</source>
        <translation>u [Codes]</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="65"/>
        <source>codes</source>
        <translation>Codes</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="64"/>
        <source>Predicted controller output</source>
        <translation>Vorhergesagte Stellgröße</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="70"/>
        <source>setpoint</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="72"/>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="75"/>
        <source>baseline</source>
        <translation>Vergleich</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="73"/>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="76"/>
        <source>predicted</source>
        <translation>vorhergesagt</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="74"/>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="77"/>
        <source>measured</source>
        <translation>gemessen</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="103"/>
        <source>Closed-loop step</source>
        <translation>Regelkreis-Sprung</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="107"/>
        <source>|L| [dB]</source>
        <translation>|L| [dB]</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="107"/>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="109"/>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="138"/>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="107"/>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="139"/>
        <source>dB</source>
        <translation>dB</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="107"/>
        <source>Loop gain</source>
        <translation>Kreisverstärkung</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="109"/>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="138"/>
        <source>frequency [rad/s]</source>
        <translation>Frequenz [rad/s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="109"/>
        <source>arg L [°]</source>
        <translation>arg L [°]</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="109"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="109"/>
        <source>Loop phase</source>
        <translation>Phase des offenen Kreises</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="115"/>
        <source>|L|</source>
        <translation>|L|</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="116"/>
        <source>arg L</source>
        <translation>arg L</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="136"/>
        <source>Loop Bode (GM, PM)</source>
        <translation>Bode offener Kreis (AR, PR)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="138"/>
        <source>|S| [dB]</source>
        <translation>|S| [dB]</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="138"/>
        <source>Sensitivity</source>
        <translation>Empfindlichkeit</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="142"/>
        <source>|S|</source>
        <translation>|S|</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="148"/>
        <source>Sensitivity |S| (Ms)</source>
        <translation>Empfindlichkeit |S| (Ms)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="166"/>
        <source>baseline (applied)</source>
        <translation>Vergleich (angewandt)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="166"/>
        <source>baseline (paper)</source>
        <translation>Vergleich (Artikel)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="179"/>
        <source>GM %1 dB</source>
        <translation>AR %1 dB</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="182"/>
        <source>PM %1°</source>
        <translation>PR %1°</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="185"/>
        <source>Ms %1</source>
        <translation>Ms %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="205"/>
        <source>no controller settles before this at this undershoot</source>
        <translation>Bei diesem Unterschwingen regelt kein Regler früher aus</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="207"/>
        <source>%1 s at %2 % undershoot (RHP zero %3 rad/s)</source>
        <translation>%1 s bei %2 % Unterschwingen (RHP-Nullstelle %3 rad/s)</translation>
    </message>
</context>
<context>
    <name>piezo::ui::RecordSource</name>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="26"/>
        <source>Data</source>
        <translation>Daten</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="32"/>
        <source>A step test or identification run of this session, or an imported CSV file (u in DAC codes, y in sensor counts)</source>
        <translation>Ein Sprungversuch oder Identifikationslauf dieser Sitzung oder eine importierte CSV-Datei (u in DAC-Codes, y in Sensor-Counts)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="34"/>
        <source>Identification data</source>
        <translation>Identifikationsdaten</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="35"/>
        <source>&amp;Source</source>
        <translation>&amp;Quelle</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="37"/>
        <source>&amp;Import CSV…</source>
        <translation>CSV &amp;importieren…</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="37"/>
        <source>Read t, u, y columns from a CSV file (or drop the file here)</source>
        <translation>Die Spalten t, u, y aus einer CSV-Datei lesen (oder die Datei hier ablegen)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="46"/>
        <source>Time column (s)</source>
        <translation>Zeitspalte (s)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="47"/>
        <source>Input column (DAC codes)</source>
        <translation>Eingangsspalte (DAC-Codes)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="48"/>
        <source>Output column (sensor counts)</source>
        <translation>Ausgangsspalte (Sensor-Counts)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="49"/>
        <source>CSV t, u, y</source>
        <translation>CSV t, u, y</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="54"/>
        <location filename="../ui/pages/identification/record_source.cpp" line="65"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="55"/>
        <source>from t</source>
        <translation>aus t</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="56"/>
        <source>Sample time of a CSV without a time column</source>
        <translation>Abtastzeit einer CSV-Datei ohne Zeitspalte</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="57"/>
        <source>CSV ts</source>
        <translation>Abtastzeit</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="68"/>
        <source>Range start</source>
        <translation>Bereichsanfang</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="69"/>
        <source>Range end</source>
        <translation>Bereichsende</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="71"/>
        <source>All</source>
        <translation>Alles</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="72"/>
        <source>Fit the whole record</source>
        <translation>Die ganze Aufzeichnung anpassen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="76"/>
        <source>Range from</source>
        <translation>Bereich von</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="77"/>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="80"/>
        <source>Score every model on a second record and recommend by that fit</source>
        <translation>Jedes Modell an einer zweiten Aufzeichnung bewerten und nach diesem Fit empfehlen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="81"/>
        <source>&amp;Validate on</source>
        <translation>&amp;Validierung</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="90"/>
        <source>Import a step record</source>
        <translation>Eine Sprungaufzeichnung importieren</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="90"/>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV-Dateien (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="119"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="128"/>
        <source>Imported step</source>
        <translation>Importierter Sprung</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="131"/>
        <source>%1 run %2 · %3 · %4</source>
        <translation>%1 Lauf %2 · %3 · %4</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="129"/>
        <source>Step test</source>
        <translation>Sprungversuch</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="126"/>
        <source>Identification</source>
        <translation>Identifikation</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="141"/>
        <source>CSV %1</source>
        <translation>CSV %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="186"/>
        <location filename="../ui/pages/identification/record_source.cpp" line="222"/>
        <source>%1: %2 samples every %3 s</source>
        <translation>%1: %2 Abtastwerte alle %3 s</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ReferencePathBox</name>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="14"/>
        <source>Reference path (2dof)</source>
        <translation>Referenzpfad (2dof)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="35"/>
        <source>Setpoint filter Fr(s) = G(s)/K: the PID&apos;s setpoint follows the model&apos;s own response</source>
        <translation>Sollwertfilter Fr(s) = G(s)/K: Der Sollwert des PID folgt der Antwort des Modells selbst</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="39"/>
        <source>Feedforward Fu(s) = 1/K, DAC codes per count, added to the PID&apos;s output</source>
        <translation>Vorsteuerung Fu(s) = 1/K, DAC-Codes je Count, zum Ausgang des PID addiert</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="41"/>
        <source>Impulse shaper T:A,... (s, amplitude): the setpoint enters in these parts</source>
        <translation>Impulsformer T:A,... (s, Amplitude): Der Sollwert wirkt in diesen Teilen</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="43"/>
        <source>Fr(s)</source>
        <translation>Fr(s)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="44"/>
        <source>Fu(s)</source>
        <translation>Fu(s)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="45"/>
        <source>Shaper</source>
        <translation>Formung</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="47"/>
        <source>Remove path</source>
        <translation>Pfad entfernen</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="48"/>
        <source>Predict, apply and run the PID alone</source>
        <translation>Den PID allein vorhersagen, übertragen und ausführen</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="60"/>
        <source>None: the PID alone follows the setpoint (the 2dof method designs one).</source>
        <translation>Keiner: Der PID allein folgt dem Sollwert (das Verfahren 2dof entwirft einen).</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="66"/>
        <source>%n impulse(s) over %1 s, then Fr and Fu; the PID corrects what the model misses.</source>
        <translation>
            <numerusform>%n Impuls über %1 s, dann Fr und Fu; der PID korrigiert, was das Modell verfehlt.</numerusform>
            <numerusform>%n Impulse über %1 s, dann Fr und Fu; der PID korrigiert, was das Modell verfehlt.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>piezo::ui::ResultView</name>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="87"/>
        <source>The run&apos;s result</source>
        <translation>Das Ergebnis des Laufs</translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="92"/>
        <source>The run&apos;s result, second plot</source>
        <translation>Das Ergebnis des Laufs, zweites Diagramm</translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="117"/>
        <source>No result yet.</source>
        <translation>Noch kein Ergebnis.</translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="135"/>
        <source>Warnings: %1</source>
        <translation>Warnungen: %1</translation>
    </message>
</context>
<context>
    <name>piezo::ui::RunsModel</name>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="57"/>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="59"/>
        <source>completed</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="61"/>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="63"/>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="65"/>
        <source>interrupted</source>
        <translation>unterbrochen</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="104"/>
        <source> (crash)</source>
        <translation> (Absturz)</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="111"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="121"/>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="121"/>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="122"/>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="122"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="123"/>
        <source>Started</source>
        <translation>Beginn</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="123"/>
        <source>Duration (wall)</source>
        <translation>Dauer (Uhrzeit)</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="124"/>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
</context>
<context>
    <name>piezo::ui::SessionPage</name>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="41"/>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="43"/>
        <location filename="../ui/pages/session_page.cpp" line="49"/>
        <source>all</source>
        <translation>alle</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="47"/>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="55"/>
        <source>Use for Verify</source>
        <translation>Für Verifikation verwenden</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="55"/>
        <source>Invert this sweep&apos;s fit on the Verify page</source>
        <translation>Den Fit dieser Kennlinie auf der Seite „Verifizieren“ invertieren</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="57"/>
        <source>Export run…</source>
        <translation>Lauf exportieren…</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="58"/>
        <source>The run&apos;s samples as CSV (with a .meta.json sidecar) and the run as JSON</source>
        <translation>Die Abtastwerte des Laufs als CSV (mit einer .meta.json-Begleitdatei) und den Lauf als JSON</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="171"/>
        <source>Export run %1</source>
        <translation>Lauf %1 exportieren</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="173"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="179"/>
        <source>exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="110"/>
        <source>Session &lt;b&gt;%1&lt;/b&gt; — %2 runs</source>
        <translation>Sitzung &lt;b&gt;%1&lt;/b&gt; — %2 Läufe</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="113"/>
        <source>No session open</source>
        <translation>Keine Sitzung geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="144"/>
        <source>Select a run to see it.</source>
        <translation>Einen Lauf wählen, um ihn zu sehen.</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="147"/>
        <source>run %1: %2, %3
started %4
device %5
software %6
</source>
        <translation>Lauf %1: %2, %3
begonnen %4
Gerät %5
Software %6
</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="153"/>
        <source>message: %1
</source>
        <translation>Meldung: %1
</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="156"/>
        <source>INTERRUPTED: the program or the machine stopped during this run; its data up to then is kept.
</source>
        <translation>UNTERBROCHEN: Programm oder Rechner hielten während dieses Laufs an; seine Daten bis dahin bleiben erhalten.
</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="158"/>
        <source>
parameters
</source>
        <translation>
Parameter
</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="162"/>
        <source>No result stored (%1); %2 samples.</source>
        <translation>Kein Ergebnis gespeichert (%1); %2 Abtastwerte.</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="188"/>
        <source>no session is open</source>
        <translation>keine Sitzung geöffnet</translation>
    </message>
</context>
<context>
    <name>piezo::ui::StructureBox</name>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="13"/>
        <source>Structures</source>
        <translation>Strukturen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="17"/>
        <source>The paper&apos;s nine (TABLE I)</source>
        <translation>Die neun des Artikels (TABELLE I)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="18"/>
        <source>All up to 4 poles (20)</source>
        <translation>Alle bis 4 Pole (20)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="19"/>
        <source>Custom (tick below)</source>
        <translation>Eigene (unten ankreuzen)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="20"/>
        <source>Structures to fit</source>
        <translation>Anzupassende Strukturen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="28"/>
        <source>%1z</source>
        <translation>%1z</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="30"/>
        <source>%1p</source>
        <translation>%1p</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="38"/>
        <source>d</source>
        <translation>d</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="41"/>
        <source>%1 poles, %2 zeros, with a delay</source>
        <translation>%1 Pole, %2 Nullstellen, mit Totzeit</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="42"/>
        <source>%1 poles, %2 zeros</source>
        <translation>%1 Pole, %2 Nullstellen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="62"/>
        <source> pt</source>
        <translation> Pkt.</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="64"/>
        <source>The simplest stable model whose fit is within this many points of the best is recommended (the paper took 2p1z at 90.35% over 3p2z)</source>
        <translation>Empfohlen wird das einfachste stabile Modell, dessen Fit höchstens so viele Punkte unter dem besten liegt (der Artikel wählte 2p1z mit 90.35% statt 3p2z)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="66"/>
        <source>&amp;Margin</source>
        <translation>&amp;Spielraum</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="71"/>
        <source>AICc</source>
        <translation>AICc</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="72"/>
        <source>AIC</source>
        <translation>AIC</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="73"/>
        <source>BIC</source>
        <translation>BIC</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="74"/>
        <source>FPE</source>
        <translation>FPE</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="75"/>
        <source>The information criterion the table is also ranked by</source>
        <translation>Das Informationskriterium, nach dem die Tabelle zusätzlich geordnet wird</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="91"/>
        <source>custom structures: tick at least one</source>
        <translation>Eigene Strukturen: mindestens eine ankreuzen</translation>
    </message>
</context>
<context>
    <name>piezo::ui::TopView</name>
    <message>
        <location filename="../ui/plots/top_view.cpp" line="40"/>
        <source>image x (µm)</source>
        <translation>Bild x (µm)</translation>
    </message>
    <message>
        <location filename="../ui/plots/top_view.cpp" line="40"/>
        <source>image y (µm)</source>
        <translation>Bild y (µm)</translation>
    </message>
    <message>
        <location filename="../ui/plots/top_view.cpp" line="40"/>
        <location filename="../ui/plots/top_view.cpp" line="43"/>
        <source>µm</source>
        <translation>µm</translation>
    </message>
    <message>
        <location filename="../ui/plots/top_view.cpp" line="43"/>
        <source>M</source>
        <translation>M</translation>
    </message>
    <message>
        <location filename="../ui/plots/top_view.cpp" line="43"/>
        <source>Z (µm)</source>
        <translation>Z (µm)</translation>
    </message>
</context>
<context>
    <name>piezo::ui::TrialsView</name>
    <message>
        <location filename="../ui/pages/tuning/trials_view.cpp" line="21"/>
        <source>PID trials of the channel</source>
        <translation>PID-Versuche des Kanals</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/trials_view.cpp" line="33"/>
        <source>&amp;Back to this trial</source>
        <translation>&amp;Zurück zu diesem Versuch</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/trials_view.cpp" line="34"/>
        <source>Put the selected trial&apos;s gains in the fields</source>
        <translation>Die Verstärkungen des gewählten Versuchs in die Felder übernehmen</translation>
    </message>
</context>
<context>
    <name>piezo::ui::TunePresets</name>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="15"/>
        <source>Automatic tuning</source>
        <translation>Automatische Einstellung</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="19"/>
        <source>The paper&apos;s gains</source>
        <translation>Die Verstärkungen des Artikels</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="20"/>
        <source>Phase margin (pm)</source>
        <translation>Phasenreserve (pm)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="21"/>
        <source>Least ITAE (itae)</source>
        <translation>Kleinstes ITAE (itae)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="22"/>
        <source>SIMC PI (simc)</source>
        <translation>SIMC-PI (simc)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="23"/>
        <source>Two degrees of freedom (2dof)</source>
        <translation>Zwei Freiheitsgrade (2dof)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="25"/>
        <source>&amp;Method</source>
        <translation>&amp;Methode</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="37"/>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="37"/>
        <source>pm: the phase margin to meet</source>
        <translation>pm: die einzuhaltende Phasenreserve</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="38"/>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="44"/>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="39"/>
        <source>itae, 2dof: the largest overshoot allowed</source>
        <translation>itae, 2dof: das größte zulässige Überschwingen</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="41"/>
        <source>pm, itae, 2dof: the largest sensitivity peak allowed (1.0 = the method&apos;s own default: 1.8 for pm, 1.6 for itae and 2dof)</source>
        <translation>pm, itae, 2dof: die größte zulässige Empfindlichkeitsspitze (1.0 = Voreinstellung des Verfahrens: 1.8 für pm, 1.6 für itae und 2dof)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="43"/>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="45"/>
        <source>itae, 2dof: the largest inverse response (the RHP zero&apos;s dip) allowed</source>
        <translation>itae, 2dof: die größte zulässige Gegenreaktion (der Einbruch durch die RHP-Nullstelle)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="48"/>
        <source>PM ≥</source>
        <translation>PM ≥</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="50"/>
        <source>OS ≤</source>
        <translation>Ü ≤</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="52"/>
        <source>Ms ≤</source>
        <translation>Ms ≤</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="54"/>
        <source>US ≤</source>
        <translation>U ≤</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="57"/>
        <source>&amp;Tune</source>
        <translation>&amp;Entwerfen</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="58"/>
        <source>Fill the gains with the method&apos;s design for the model (Ctrl+T)</source>
        <translation>Die Verstärkungen mit dem Entwurf des Verfahrens für das Modell füllen (Ctrl+T)</translation>
    </message>
</context>
<context>
    <name>piezo::ui::TuningPage</name>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="35"/>
        <location filename="../ui/pages/tuning_page.cpp" line="120"/>
        <source>the paper&apos;s eq. (1)</source>
        <translation>Gl. (1) des Artikels</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="109"/>
        <source>typed</source>
        <translation>eingegeben</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="114"/>
        <source>channel %1 has no active model yet: identify one and press &quot;Use for control&quot;</source>
        <translation>Kanal %1 hat noch kein aktives Modell: eines identifizieren und „Für die Regelung verwenden“ drücken</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="175"/>
        <source>the reference path was designed for the previous model: removed (Tune with 2dof designs one for this model)</source>
        <translation>Der Referenzpfad war für das vorige Modell entworfen: entfernt (Einstellen mit 2dof entwirft einen für dieses Modell)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="190"/>
        <source>%1 from %2</source>
        <translation>%1 aus %2</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="273"/>
        <source>the prediction stops at %1 s (%2 samples of %3 s): a longer sample time shows the whole %4 s</source>
        <translation>Die Vorhersage endet bei %1 s (%2 Abtastwerte zu %3 s): eine längere Abtastzeit zeigt die ganzen %4 s</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="367"/>
        <source>tuning (%1)…</source>
        <translation>Einstellung (%1)…</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="373"/>
        <source>%1 found no design: %2</source>
        <translation>%1 fand keinen Entwurf: %2</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="381"/>
        <source>%1: settling %2 s, overshoot %3%, Ms %4</source>
        <translation>%1: Einschwingzeit %2 s, Überschwingen %3%, Ms %4</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="127"/>
        <source>tuning failed: %1</source>
        <translation>Einstellung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="402"/>
        <source>an unstable loop is not applied</source>
        <translation>Ein instabiler Regelkreis wird nicht angewandt</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="405"/>
        <source>not connected</source>
        <translation>nicht verbunden</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="420"/>
        <source>applied, through the PI inverse</source>
        <translation>angewendet, über die PI-Inverse</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="421"/>
        <source>applied</source>
        <translation>angewandt</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="422"/>
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="425"/>
        <source>not applied: %1</source>
        <translation>nicht angewandt: %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="434"/>
        <source>an unstable loop is not run</source>
        <translation>Ein instabiler Regelkreis wird nicht gefahren</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="457"/>
        <source>closed-loop step of %1 nm running (%2 s)…</source>
        <translation>Regelkreis-Sprung um %1 nm läuft (%2 s)…</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="481"/>
        <source>closed-loop step done: settling %1 s measured, %2 s predicted</source>
        <translation>Regelkreis-Sprung fertig: Einschwingzeit %1 s gemessen, %2 s vorhergesagt</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="487"/>
        <source>the closed-loop step did not complete: %1</source>
        <translation>Der Regelkreis-Sprung wurde nicht beendet: %1</translation>
    </message>
</context>
</TS>
