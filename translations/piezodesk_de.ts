<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/report.cpp" line="61"/>
        <source>&lt;h1&gt;PiezoDesk session report&lt;/h1&gt;&lt;p&gt;Session &lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Written %2&lt;br&gt;Device: %3&lt;br&gt;%4 runs&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="66"/>
        <source>(no run reached a device)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="70"/>
        <source>&lt;h2&gt;Runs&lt;/h2&gt;&lt;table&gt;&lt;tr&gt;&lt;th&gt;run&lt;/th&gt;&lt;th&gt;kind&lt;/th&gt;&lt;th&gt;channel&lt;/th&gt;&lt;th&gt;status&lt;/th&gt;&lt;th&gt;started&lt;/th&gt;&lt;th&gt;result&lt;/th&gt;&lt;/tr&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="121"/>
        <source>PiezoDesk session report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="127"/>
        <source>%1: the report could not be written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="138"/>
        <source>%1: the file name must end in .png, .svg or .pdf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="143"/>
        <source>plot size %1 x %2 mm: each side must be 10..2000 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="153"/>
        <source>%1 could not be written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="65"/>
        <source>channel %1: %2 V is outside 0..150 V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="72"/>
        <source>channel %1: DAC code %2 is outside 0..65535</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="79"/>
        <source>channel %1: slew %2 V/s is outside (0, 1e6]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="154"/>
        <source>overview of %1 channels: 1..%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="189"/>
        <source>channel %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="191"/>
        <source>channel %1: setpoint weights b and c must lie in 0..1, not %2 and %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="236"/>
        <source>channel %1: setpoint is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="270"/>
        <location filename="../core/device/controller.cpp" line="310"/>
        <source>channel %1: the increment must be &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="277"/>
        <location filename="../core/device/controller.cpp" line="317"/>
        <source>channel %1: at least one cycle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="344"/>
        <source>recorder decimation must be &gt;= 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="358"/>
        <source>record limit %1 outside 1..20000</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="372"/>
        <source>watchdog must be 0 (off) to 3600 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="33"/>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="34"/>
        <source>the window holds %1 samples; at least %2 are needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="59"/>
        <source>the window spans a gap in the record (a new trace segment starts at %1 s): fits resume when a whole window follows it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="68"/>
        <source>the window is not evenly sampled: the step at %1 s is %2 s against the sample time %3 s (the record rate changed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="81"/>
        <source>the input is constant over the window (%1 V): excite the channel (staircase or sine)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::device::DeviceClient</name>
    <message>
        <location filename="../core/device/device_client.cpp" line="64"/>
        <source>cannot connect to %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="72"/>
        <source>%1 did not identify itself: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="78"/>
        <source>reconnected to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="103"/>
        <source>disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="120"/>
        <source>not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="143"/>
        <source>unexpected data from the controller ignored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="154"/>
        <source>malformed binary block</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="172"/>
        <source>%1: the controller gave no verdict (not authenticated?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="183"/>
        <source>controller event: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="187"/>
        <source>%1 refused: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="193"/>
        <source>%1: unexpected verdict &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="204"/>
        <source>no answer to &apos;%1&apos; within %2 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="220"/>
        <source>link to %1 lost: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::device::RecorderStream</name>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="105"/>
        <source>cannot start the recorder: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="95"/>
        <source>cannot read the servo rate: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="118"/>
        <source>cannot read channel %1&apos;s calibration: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="200"/>
        <source>recorder read of channel %1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="205"/>
        <source>malformed recorder block from channel %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment</name>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="98"/>
        <source>Initialization</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="99"/>
        <source>0 V, read the displacement every 50 ms 100 times and average: the zero position (paper, section II).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="106"/>
        <source>Steady-state sweep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="107"/>
        <source>A staircase over the voltage range run by the device, each level averaged: the static curve of eq. (2) and the hysteresis loop of Fig. 5.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="120"/>
        <source>Step test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="121"/>
        <source>A voltage step run by the device, recorded every 10 ms until the response settles: the data TABLE I is identified from (paper, section III).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="128"/>
        <source>Open-loop verification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="129"/>
        <source>Each target displacement is turned into a voltage by the inverse of the static curve (eq. (7)), applied, and compared with what the stack reaches (eqs. (8)-(9)).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="133"/>
        <source>Targets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="141"/>
        <source>Target outputs in sensor counts, comma separated (the paper&apos;s 17779 and 57220).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="160"/>
        <source>Closed-loop test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="161"/>
        <source>The PID runs on the device against a reference; the measured response is compared with the simulation of the identified model (section IV-C, Fig. 6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="197"/>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="205"/>
        <source>The model the prediction simulates: NUM/DEN[:DELAY] or a file from piezoctl identify --format json (its recommended model); empty: eq. (1) at eq. (2)&apos;s gain.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="331"/>
        <source>model: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="339"/>
        <source>G(s) = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="219"/>
        <source>Identification run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="220"/>
        <source>Initialization, then a step test, then TABLE I and the recommended model (paper, section III).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="412"/>
        <source>sweep-run: there is no run %1 in the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="417"/>
        <source>sweep-run: run %1 is not a completed sweep with a fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="433"/>
        <source>there is no run %1 in the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="439"/>
        <source>run %1 is a %2 run (%3), not a completed step test or identification run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="453"/>
        <source>run %1 has %2 samples on channel %3; a step test needs at least 10</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="467"/>
        <source>run %1, sample %2 (t = %3 s): no %4; identification works in DAC codes and sensor counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="472"/>
        <source>DAC code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="472"/>
        <source>sensor counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="483"/>
        <source>run %1, sample %2: time %3 s is not after the previous sample&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="492"/>
        <source>run %1, sample %2: step %3 s differs from the sample time %4 s by more than 1% (uneven sampling)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="501"/>
        <source>%1 run %2, channel %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="514"/>
        <source>unknown experiment &apos;%1&apos; (%2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::ClosedLoopExperiment</name>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="120"/>
        <source>the reference spans %1..%2 nm, beyond the stroke 0..%3 nm (0..150 V at %4 counts per code, %5 nm per count)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="134"/>
        <source>PID gains refused: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="136"/>
        <source>setpoint weights b and c must lie in 0..1, not %1 and %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="140"/>
        <source>reference must be step, triangle or sine, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="142"/>
        <source>sample period must be 0.001..10 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="145"/>
        <source>pre-step time must be 0..1e4 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="147"/>
        <source>duration must be 10 samples to 1e5 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="149"/>
        <source>setpoint must be a number of nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="151"/>
        <source>the step must be a non-zero number of nm, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="154"/>
        <source>amplitude must be &gt; 0 nm, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="156"/>
        <source>period must be 10 samples to 1e5 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="158"/>
        <source>cycles must be 1..1000, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="160"/>
        <source>offset must be a number of nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="163"/>
        <source>the prediction model (%1) is not a stable transfer function</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="166"/>
        <source>the prediction model&apos;s DC gain must be &gt; 0 counts per code, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="169"/>
        <source>the nominal calibration must be &gt; 0 nm per count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="183"/>
        <source>reading the channel&apos;s position and calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="212"/>
        <source>starting the reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="223"/>
        <source>setting the PID gains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="225"/>
        <source>configuring the recorder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="228"/>
        <source>closing the loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="240"/>
        <source>the device opened the loop at t = %1 s (emergency stop or watchdog)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="248"/>
        <source>closed loop: %1 s of %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="264"/>
        <source>only %1 records arrived</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="323"/>
        <source>the prediction failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="406"/>
        <source>the PID trial is not stored: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::Experiment</name>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="40"/>
        <source>lost the link to %1 during the run (the device ramps its outputs to 0 V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="60"/>
        <source>channel must be 1..%1, not %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="81"/>
        <source>not connected to a device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="95"/>
        <source>the run is not stored: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="120"/>
        <source>taking control of the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="122"/>
        <source>bringing channel %1 to 0 V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="123"/>
        <source>reading the servo rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="136"/>
        <source>cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="146"/>
        <source>%1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="157"/>
        <source>recorder: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="159"/>
        <source>the device lost %1 records (the host read too slowly)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="232"/>
        <source>making channel %1 safe failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::IdentifyExperiment</name>
    <message>
        <location filename="../core/experiment/identify.cpp" line="72"/>
        <source>identification: fitting %1 structures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/identify.cpp" line="95"/>
        <source>identification: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::InitExperiment</name>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="32"/>
        <source>samples must be 2..100000, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="34"/>
        <source>period must be 0.001..60 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="36"/>
        <source>drift warning threshold must be &gt;= 0 nm, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="48"/>
        <source>configuring the recorder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="49"/>
        <source>reading the device time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="57"/>
        <source>initialization: %1/%2 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="87"/>
        <source>drift of %1 nm over %2 s exceeds %3 nm: the stack was not at rest</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::Reader</name>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="240"/>
        <source>&apos;%1&apos; is not a parameter of %2 (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="260"/>
        <source>%1 must be a number, not &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="279"/>
        <source>%1 must be a whole number, not &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="291"/>
        <source>%1: &apos;%2&apos; is not a number</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::StepExperiment</name>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="113"/>
        <source>%1 must be 0..150 V, not %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="115"/>
        <source>the step from %1 V to %2 V is smaller than one DAC code (2.29 mV)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="118"/>
        <source>sample period must be 0.001..10 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="120"/>
        <source>pre-step time must be 0..1000 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="122"/>
        <source>max-duration must be more than the pre-step time (%1 s) and at most 1e5 s, not %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="127"/>
        <source>settling window must be at least one sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="129"/>
        <source>settling hold must be &gt;= 0 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="131"/>
        <source>settling band must be in (0, 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="144"/>
        <source>configuring the recorder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="147"/>
        <source>starting the step sequence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="165"/>
        <source>step test: %1 s of at most %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="170"/>
        <source>no steady state within %1 s; the record ends there</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::SweepExperiment</name>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="56"/>
        <source>from must be 0..150 V, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="58"/>
        <source>to must be 0..150 V, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="60"/>
        <source>to (%1 V) must be above from (%2 V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="63"/>
        <source>increment must be at least one DAC code (0.0023 V), not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="66"/>
        <source>increment (%1 V) must not exceed the range (%2 V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="69"/>
        <source>dwell must be more than 0 and at most 1e4 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="71"/>
        <source>averaging fraction must be in (0, 1], not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="74"/>
        <source>direction must be up, down or updown, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="76"/>
        <source>fit degree must be 1..5, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="95"/>
        <source>configuring the recorder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="98"/>
        <source>starting the staircase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="114"/>
        <source>reading the staircase&apos;s state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="117"/>
        <source>sweep: %1 levels of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="119"/>
        <source>the staircase was aborted on the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="177"/>
        <source>only %1 levels were recorded, too few for the fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="186"/>
        <source>steady-state fit: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="212"/>
        <source>%1 levels recorded of %2 expected</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::VerifyExperiment</name>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="232"/>
        <source>at least one target is needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="234"/>
        <source>the static slope must be &gt; 0 counts per code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="236"/>
        <source>the static intercept must be finite</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="238"/>
        <source>settle must be 0..1e4 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="240"/>
        <source>average must be in (0, 1e4] s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="242"/>
        <source>the output range must be &gt; 0 counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="245"/>
        <source>the static map cannot be inverted: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="248"/>
        <source>target %1 counts is outside the reachable range %2..%3 counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="272"/>
        <source>configuring the recorder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="274"/>
        <source>reading the device time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="289"/>
        <source>applying DAC code %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="305"/>
        <source>verification: target %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::session::AppSession</name>
    <message>
        <location filename="../core/session/app_session.cpp" line="61"/>
        <source>connecting to %1</source>
        <translation type="unfinished">verbinde mit %1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="84"/>
        <source>link to %1 lost: reconnecting (the device&apos;s watchdog ramps its outputs to 0 V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="88"/>
        <source>disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="90"/>
        <source>connected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="111"/>
        <source>read-only: another host holds control of the controller</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="119"/>
        <source>not connected: %1 V not sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="121"/>
        <source>channel %1 is running an experiment: cancel it first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="126"/>
        <source>channel %1 set to %2 V</source>
        <translation type="unfinished">Kanal %1 auf %2 V gesetzt</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="128"/>
        <source>channel %1: %2 V refused: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="136"/>
        <source>EMERGENCY STOP: every output ramped to 0 V</source>
        <translation type="unfinished">NOT-AUS: alle Ausgänge auf 0 V gefahren</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="137"/>
        <source>emergency stop failed: %1</source>
        <translation type="unfinished">Not-Aus fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="216"/>
        <source>channel %1: the recorder lost %2 records (a gap in the trace)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="237"/>
        <source>channel %1: the controller restarted (its clock went back from %2 s to %3 s); the trace starts again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="294"/>
        <source>no session is open: the model cannot be kept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="313"/>
        <source>channel %1 controls with %2 (%3): %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="347"/>
        <source>not connected: the gains were not sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="351"/>
        <source>channel %1: PID gains refused: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="357"/>
        <source>channel %1 runs Kp %2, Ki %3, Kd %4, N %5, b %6, c %7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="406"/>
        <source>run %1 was interrupted (the program or the machine stopped during it); its data up to then is kept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="410"/>
        <source>session %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="420"/>
        <source>an experiment is running: the session cannot change now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="463"/>
        <source>not connected: the %1 was not started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="465"/>
        <source>channel %1 is already running a %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="487"/>
        <source>%1 on channel %2 started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="506"/>
        <source>%1 on channel %2 (run %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="508"/>
        <source>%1 completed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="510"/>
        <source>%1 cancelled: the channel is at 0 V in open loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="513"/>
        <source>%1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="515"/>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::session::OnlineModel</name>
    <message>
        <location filename="../core/session/online_model.cpp" line="127"/>
        <source>channel %1: the excitation ended with the link (the device&apos;s watchdog ramps the outputs to 0 V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="145"/>
        <source>The structure must have 1 to 6 poles, not %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="147"/>
        <source>The structure&apos;s zeros (%1) must be at least 0 and fewer than its poles (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="151"/>
        <source>The window must be a positive number of seconds.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="155"/>
        <source>The window must hold at least %1 samples: %2 s at the live rate of %3 Hz holds %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="163"/>
        <source>The window must fit in the channel&apos;s buffer: %1 s at %2 Hz is more than its %3 samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="169"/>
        <source>The period must be a positive number of seconds.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="176"/>
        <source>online model: options refused: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="199"/>
        <source>channel %1 does not exist (1 to %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="317"/>
        <source>channel %1&apos;s buffer was reset (the controller restarted): the next fit waits for %2 s of new data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="325"/>
        <source>the previous fit is still running: the window ending at %1 s was skipped (a longer period or a shorter window avoids this)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="362"/>
        <source>the fit of the window failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="398"/>
        <source>not connected: channel %1 was not excited</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="400"/>
        <source>another host holds control of the controller: channel %1 was not excited</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="404"/>
        <source>channel %1 is running a %2: cancel it first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="409"/>
        <source>the excitation&apos;s levels must be within 0..150 V, not %1..%2 V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="413"/>
        <source>the excitation&apos;s low level (%1 V) must be below its high level (%2 V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="417"/>
        <source>the excitation&apos;s period must be a positive number of seconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="419"/>
        <source>the excitation needs at least one cycle, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="432"/>
        <source>channel %1: online-model staircase %2..%3 V, %4 cycles of %5 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="447"/>
        <source>channel %1: the sine excitation was refused: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="449"/>
        <source>channel %1: online-model sine %2..%3 V, %4 cycles of %5 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="474"/>
        <source>channel %1: the staircase excitation was refused: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="498"/>
        <source>channel %1: the excitation is done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="501"/>
        <source>channel %1: the excitation was aborted (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="510"/>
        <source>channel %1: the excitation was stopped (the output holds its last value)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::ChannelOverview</name>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="21"/>
        <source>Ch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="21"/>
        <source>nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="21"/>
        <source>V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="21"/>
        <source>Loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="21"/>
        <source>Seq</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="34"/>
        <source>Channel %1: manipulator %2, axis %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="78"/>
        <source>closed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="78"/>
        <source>open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="86"/>
        <source>a sequence or an experiment is running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="86"/>
        <source>idle</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::ExperimentPage</name>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="56"/>
        <source>Parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="76"/>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="78"/>
        <source>Run the experiment on the selected channel (Ctrl+R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="80"/>
        <source>Cancel</source>
        <translation type="unfinished">Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="83"/>
        <source>Stop the run; the channel goes to 0 V in open loop and the data so far is kept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="84"/>
        <source>Run again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="86"/>
        <source>Run once more with the parameters of the last run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="87"/>
        <source>Defaults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="88"/>
        <source>The paper&apos;s values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="100"/>
        <source>Idle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="129"/>
        <source>Live data of this run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="117"/>
        <source>device time [s]</source>
        <translation type="unfinished">Gerätezeit [s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="117"/>
        <source>displacement [nm]</source>
        <translation type="unfinished">Auslenkung [nm]</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="117"/>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="117"/>
        <source>nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="119"/>
        <source>output [V]</source>
        <translation type="unfinished">Ausgang [V]</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="120"/>
        <source>displacement</source>
        <translation type="unfinished">Auslenkung</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="122"/>
        <source>output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="130"/>
        <source>Result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="162"/>
        <source>Start a run to see its result here; stored runs are on the Session page.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="170"/>
        <source>Channel &lt;b&gt;%1 (%2)&lt;/b&gt; — choose another in the channel overview</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="187"/>
        <source>Inverse: the line of slope and intercept given here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="189"/>
        <source>Inverse: the fit of sweep run %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="193"/>
        <source>Inverse: the fit of %1, the session&apos;s last sweep of this channel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="195"/>
        <source>Inverse: eq. (2) (no completed sweep of this channel in the session).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="204"/>
        <source>Not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="205"/>
        <source>This channel is running an experiment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="208"/>
        <source>Run on channel %1 (Ctrl+R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="225"/>
        <source>Running…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="228"/>
        <source>Not started: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="235"/>
        <source>Running on channel %1 (run %2)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="240"/>
        <source>%1 — ETA %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="268"/>
        <source>Completed: run %1 on channel %2, stored in the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="275"/>
        <source>Cancelled: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="275"/>
        <source>&lt;b&gt;Failed:&lt;/b&gt; %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="277"/>
        <source> — the channel is left at 0 V in open loop; what was measured is kept in run %1 (%2 samples). &quot;Run again&quot; repeats it with the same parameters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="282"/>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="283"/>
        <source>The run failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::IdentificationPage</name>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="108"/>
        <source>&lt;b&gt;Identification&lt;/b&gt; — TABLE I of the paper (section III-B)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="113"/>
        <source>Data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="119"/>
        <source>A step test or identification run of this session, or an imported CSV file (u in DAC codes, y in sensor counts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="121"/>
        <source>Identification data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="122"/>
        <source>&amp;Source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="123"/>
        <source>&amp;Import CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="124"/>
        <source>Read t, u, y columns from a CSV file (or drop the file here)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="133"/>
        <source>Time column (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="134"/>
        <source>Input column (DAC codes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="135"/>
        <source>Output column (sensor counts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="136"/>
        <source>CSV t, u, y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="141"/>
        <location filename="../ui/pages/identification_page.cpp" line="151"/>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="142"/>
        <source>from t</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="143"/>
        <source>Sample time of a CSV without a time column</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="144"/>
        <source>CSV ts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="155"/>
        <source>Range start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="156"/>
        <source>Range end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="158"/>
        <source>All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="159"/>
        <source>Fit the whole record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="161"/>
        <source>Range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="164"/>
        <source>Score every model on a second record and recommend by that fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="165"/>
        <source>&amp;Validate on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="169"/>
        <source>Structures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="173"/>
        <source>The paper&apos;s nine (TABLE I)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="174"/>
        <source>All up to 4 poles (20)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="175"/>
        <source>Custom (tick below)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="176"/>
        <source>Structures to fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="184"/>
        <source>%1z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="186"/>
        <source>%1p</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="194"/>
        <source>d</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="197"/>
        <source>%1 poles, %2 zeros, with a delay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="198"/>
        <source>%1 poles, %2 zeros</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="218"/>
        <source> pt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="220"/>
        <source>The simplest stable model whose fit is within this many points of the best is recommended (the paper took 2p1z at 90.35% over 3p2z)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="222"/>
        <source>&amp;Margin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="227"/>
        <source>AICc</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="228"/>
        <source>AIC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="229"/>
        <source>BIC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="230"/>
        <source>FPE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="231"/>
        <source>The information criterion the table is also ranked by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="237"/>
        <source>I&amp;dentify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="239"/>
        <source>Fit every structure to the selected range (Ctrl+Return)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="241"/>
        <source>Cancel</source>
        <translation type="unfinished">Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="249"/>
        <source>%v / %m structures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="278"/>
        <source>Identified models</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="298"/>
        <source>Cop&amp;y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="300"/>
        <source>As text (TABLE I layout)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="301"/>
        <source>As CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="303"/>
        <source>E&amp;xport…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="304"/>
        <source>The table as CSV or as JSON in piezoctl identify&apos;s schema</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="305"/>
        <source>&amp;Use for control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="308"/>
        <source>Make the selected (else the recommended) model the channel&apos;s active model and open the tuning page</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="318"/>
        <location filename="../ui/pages/identification_page.cpp" line="338"/>
        <location filename="../ui/pages/identification_page.cpp" line="341"/>
        <source>time from the record&apos;s start [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="318"/>
        <location filename="../ui/pages/identification_page.cpp" line="338"/>
        <source>y [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="318"/>
        <location filename="../ui/pages/identification_page.cpp" line="338"/>
        <location filename="../ui/pages/identification_page.cpp" line="341"/>
        <location filename="../ui/pages/identification_page.cpp" line="348"/>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="318"/>
        <location filename="../ui/pages/identification_page.cpp" line="338"/>
        <location filename="../ui/pages/identification_page.cpp" line="342"/>
        <source>counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="319"/>
        <source>Record: input and output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="321"/>
        <source>u [codes]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="322"/>
        <source>y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="323"/>
        <source>u</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="336"/>
        <source>Data (drag to select)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="339"/>
        <source>Measured and model output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="340"/>
        <source>Model output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="341"/>
        <source>y - ŷ [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="343"/>
        <location filename="../ui/pages/identification_page.cpp" line="344"/>
        <source>Residuals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="345"/>
        <source>real [1/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="345"/>
        <source>imaginary [1/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="345"/>
        <source>1/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="346"/>
        <source>Poles and zeros</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="347"/>
        <source>Pole-zero</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="348"/>
        <source>time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="348"/>
        <source>counts per code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="348"/>
        <source>counts/code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="349"/>
        <source>Step responses of the models</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="350"/>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="354"/>
        <source>|G| [dB]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="354"/>
        <location filename="../ui/pages/identification_page.cpp" line="355"/>
        <source>rad/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="354"/>
        <source>dB</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="355"/>
        <source>frequency [rad/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="355"/>
        <source>phase [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="355"/>
        <source>°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="361"/>
        <source>Bode magnitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="362"/>
        <source>Bode phase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="363"/>
        <source>Bode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="382"/>
        <source>Import a step record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="382"/>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="393"/>
        <source>cancelling…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="412"/>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="417"/>
        <source>%1 run %2 · %3 · %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="418"/>
        <source>Step test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="418"/>
        <source>Identification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="427"/>
        <source>CSV %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="469"/>
        <location filename="../ui/pages/identification_page.cpp" line="505"/>
        <source>%1: %2 samples every %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="614"/>
        <source>custom structures: tick at least one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="638"/>
        <source>select a record with at least 10 samples first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="649"/>
        <source>validation record: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="672"/>
        <source>%1 fitted (%2 of %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="678"/>
        <source>fitting %1 structures to %2 samples…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="698"/>
        <source>identification failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="710"/>
        <source>cancelled: %1 of the structures were fitted; nothing changed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="725"/>
        <source>&lt;b&gt;Recommended: %1&lt;/b&gt; (fit %2%) — %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="734"/>
        <source>&lt;b&gt;No recommendation&lt;/b&gt;: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="736"/>
        <source>%1 structures fitted in %2 s; the event loop stalled at most %3 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="760"/>
        <source>measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="793"/>
        <source>%1 poles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="796"/>
        <source>%1 zeros</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="853"/>
        <source>%1 is the active model of channel %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="863"/>
        <source>The table is on the clipboard as CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="864"/>
        <source>The table is on the clipboard as text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="871"/>
        <source>Export the identification table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="872"/>
        <source>JSON (piezoctl identify schema) (*.json);;CSV (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="880"/>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="881"/>
        <source>The table was written to %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::LivePlot</name>
    <message>
        <source>device time [s]</source>
        <translation type="vanished">Gerätezeit [s]</translation>
    </message>
    <message>
        <source>displacement [nm]</source>
        <translation type="vanished">Auslenkung [nm]</translation>
    </message>
    <message>
        <source>output [V]</source>
        <translation type="vanished">Ausgang [V]</translation>
    </message>
    <message>
        <source>displacement</source>
        <translation type="vanished">Auslenkung</translation>
    </message>
    <message>
        <source>output voltage</source>
        <translation type="vanished">Ausgangsspannung</translation>
    </message>
</context>
<context>
    <name>piezo::ui::LiveView</name>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="35"/>
        <location filename="../ui/plots/live_view.cpp" line="123"/>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="38"/>
        <source>Freeze the view; the data keep arriving (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="41"/>
        <source>History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="50"/>
        <source>Left axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="53"/>
        <location filename="../ui/plots/live_view.cpp" line="70"/>
        <location filename="../ui/plots/live_view.cpp" line="140"/>
        <source>displacement [nm]</source>
        <translation type="unfinished">Auslenkung [nm]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="54"/>
        <location filename="../ui/plots/live_view.cpp" line="140"/>
        <source>sensor [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="69"/>
        <source>device time [s]</source>
        <translation type="unfinished">Gerätezeit [s]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="70"/>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="70"/>
        <source>nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="73"/>
        <source>output [V]</source>
        <translation type="unfinished">Ausgang [V]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="123"/>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="157"/>
        <source>%1 displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="160"/>
        <source>%1 output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="187"/>
        <source>Channel %1 (%2)</source>
        <translation type="unfinished">Kanal %1 (%2)</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="239"/>
        <source>%1 counts   %2 V   t = %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="239"/>
        <source>%1 nm   %2 V   t = %3 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::LogSlider</name>
    <message>
        <location filename="../ui/widgets/log_slider.cpp" line="25"/>
        <source>%1 … %2 (released: centred on the value)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="461"/>
        <source>PiezoDesk</source>
        <translation>PiezoDesk</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="118"/>
        <source>Connection</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="87"/>
        <source>run %1 %2 %3% %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="91"/>
        <source>ETA %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="121"/>
        <source> Controller </source>
        <translation> Steuerung </translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="124"/>
        <source>sim[?profile=paper&amp;speed=10&amp;seed=1], tcp://HOST[:PORT] or serial:/dev/ttyUSB0[?baud=115200]</source>
        <translation>sim[?profile=paper&amp;speed=10&amp;seed=1], tcp://HOST[:PORT] oder serial:/dev/ttyUSB0[?baud=115200]</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="128"/>
        <location filename="../ui/main_window.cpp" line="541"/>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="229"/>
        <source>Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="238"/>
        <source>Export the result plot…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="241"/>
        <source>Export this run (CSV + JSON)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="244"/>
        <source>No run on this page yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="273"/>
        <source>Channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="288"/>
        <source>Live view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="303"/>
        <source>STOP  (all to 0 V)</source>
        <translation>STOPP  (alle auf 0 V)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="306"/>
        <source>Emergency stop: every channel to open loop and 0 V at its slew limit (Esc)</source>
        <translation>Not-Aus: jeder Kanal in den offenen Regelkreis und mit seiner Anstiegsgrenze auf 0 V (Esc)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="373"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="374"/>
        <source>&amp;New session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="379"/>
        <source>&amp;Open session…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="381"/>
        <source>Open session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="382"/>
        <source>Sessions (*.sqlite *.db);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="386"/>
        <source>&amp;Recent sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="388"/>
        <source>&amp;Import step record (CSV)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="390"/>
        <source>Import a step record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="390"/>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="396"/>
        <source>Export selected &amp;run…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="399"/>
        <source>Select a run on the Session page first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="401"/>
        <source>Export &amp;session…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="402"/>
        <source>Export &amp;plot…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="404"/>
        <source>Session &amp;report (PDF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="406"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="408"/>
        <source>&amp;Device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="409"/>
        <source>&amp;Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="410"/>
        <source>&amp;Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="412"/>
        <source>Emergency &amp;stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="414"/>
        <source>&amp;Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="418"/>
        <source>Start %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="425"/>
        <source>Cancel every run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="435"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="436"/>
        <source>&amp;About PiezoDesk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="438"/>
        <source>PiezoDesk %1 — operator application for nanoscale piezo actuators; user guide: docs/user-guide.md</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="462"/>
        <source>%1 — PiezoDesk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="463"/>
        <source>session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="588"/>
        <source>This page has no plot to export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="596"/>
        <source>Export plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="597"/>
        <source>PNG (*.png);;SVG (*.svg);;PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="602"/>
        <source>Plot size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="602"/>
        <source>Width x height in mm (96 dpi):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="611"/>
        <source>plot written to %1 (%2 x %3 mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="620"/>
        <source>Session report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="623"/>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="629"/>
        <source>report written to %1 (%2 pages)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="638"/>
        <source>Export the session into a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="644"/>
        <source>session exported: %1 files in %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="653"/>
        <source>An experiment is running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="654"/>
        <source>Closing the window cancels the running experiment; its channel goes to 0 V in open loop and the data measured so far is kept. Close anyway?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP: every output ramped to 0 V</source>
        <translation type="vanished">NOT-AUS: alle Ausgänge auf 0 V gefahren</translation>
    </message>
    <message>
        <source>emergency stop failed: %1</source>
        <translation type="vanished">Not-Aus fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="275"/>
        <location filename="../ui/main_window.cpp" line="318"/>
        <location filename="../ui/main_window.cpp" line="357"/>
        <source>Output</source>
        <translation>Ausgang</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="324"/>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="330"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="332"/>
        <source>0-150 V; the DAC resolves 2.29 mV</source>
        <translation>0-150 V; der DAC löst 2,29 mV auf</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="333"/>
        <source>Voltage</source>
        <translation>Spannung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="335"/>
        <source>Apply</source>
        <translation>Anwenden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="337"/>
        <source>0 V</source>
        <translation>0 V</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="209"/>
        <location filename="../ui/main_window.cpp" line="342"/>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="157"/>
        <source>The operator&apos;s day, in order; any step can be opened at any time (Ctrl+1 … Ctrl+9)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="190"/>
        <source>&amp;Online model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="194"/>
        <source>Re-identify the active structure on a sliding window of the live record (drift of the stack)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="214"/>
        <source>Initialize</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="215"/>
        <source>Sweep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="216"/>
        <source>Step test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="218"/>
        <source>Identify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="219"/>
        <source>Verify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="221"/>
        <source>Tune PID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="222"/>
        <source>Closed loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="356"/>
        <source>Displacement</source>
        <translation>Auslenkung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="358"/>
        <source>Device time</source>
        <translation>Gerätezeit</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="284"/>
        <source>Events</source>
        <translation>Ereignisse</translation>
    </message>
    <message>
        <source>Channel 1 (%1)</source>
        <translation type="vanished">Kanal 1 (%1)</translation>
    </message>
    <message>
        <source>Channel %1 (%2)</source>
        <translation type="vanished">Kanal %1 (%2)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="295"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>connecting to %1</source>
        <translation type="vanished">verbinde mit %1</translation>
    </message>
    <message>
        <source>channel %1 set to %2 V</source>
        <translation type="vanished">Kanal %1 auf %2 V gesetzt</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="540"/>
        <source>Disconnected</source>
        <translation>Getrennt</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="545"/>
        <source>Connecting…</source>
        <translation>Verbinde…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="546"/>
        <location filename="../ui/main_window.cpp" line="551"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="550"/>
        <source>Link lost: reconnecting…</source>
        <translation>Verbindung verloren: verbinde neu…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="556"/>
        <source>Connected: %1</source>
        <translation>Verbunden: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="558"/>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="65"/>
        <source>Control: this window</source>
        <translation>Steuerung: dieses Fenster</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="66"/>
        <source>Read-only: another host holds control</source>
        <translation>Nur lesen: ein anderer Rechner hat die Steuerung</translation>
    </message>
    <message>
        <source>channel %1: %2 records lost by the recorder (gap in the plot)</source>
        <translation type="vanished">Kanal %1: %2 Datensätze vom Rekorder verloren (Lücke im Plot)</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ModelTableModel</name>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="108"/>
        <source>%1 ★</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="113"/>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="113"/>
        <location filename="../ui/models/model_table_model.cpp" line="128"/>
        <source>no</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="128"/>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="141"/>
        <source>100 (1 - |y - ŷ| / |y - mean y|) on the estimation record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="143"/>
        <source>The fit on the second (validation) record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="145"/>
        <source>Mean squared simulation error, counts²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="147"/>
        <source>Akaike&apos;s final prediction error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="149"/>
        <source>Steady-state gain, counts per DAC code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="158"/>
        <source>#</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="160"/>
        <source>Structure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="162"/>
        <source>G(s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="164"/>
        <source>Delay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="166"/>
        <source>Fit %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="168"/>
        <source>Valid. fit %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="170"/>
        <source>MSE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="172"/>
        <source>FPE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="174"/>
        <source>AIC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="176"/>
        <source>BIC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="178"/>
        <source>Stable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="180"/>
        <source>DC gain</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::OnlineModelPanel</name>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="46"/>
        <source>&lt;b&gt;Online model&lt;/b&gt;: the active structure re-identified on a sliding window of the live record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="56"/>
        <source>The structure fitted (the active model&apos;s, when there is one)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="57"/>
        <source>Device time of data in each fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="58"/>
        <source>Device time between fits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="59"/>
        <location filename="../ui/widgets/online_model_panel.cpp" line="297"/>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="62"/>
        <source>Structure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="65"/>
        <source>Window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="67"/>
        <source>Every</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="70"/>
        <source>Staircase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="71"/>
        <source>Sine</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="73"/>
        <source>A staircase up and down (DC gain and poles stay identifiable); a sine fixes the response at its frequency only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="81"/>
        <source> V</source>
        <translation type="unfinished"> V</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="83"/>
        <source>The excitation&apos;s lowest output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="84"/>
        <source>The excitation&apos;s highest output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="85"/>
        <source>One staircase cycle or one sine period</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="89"/>
        <source> cycles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="90"/>
        <source>Cycles of the excitation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="91"/>
        <location filename="../ui/widgets/online_model_panel.cpp" line="304"/>
        <source>Excite</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="94"/>
        <source>Excitation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="100"/>
        <source>From, to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="105"/>
        <source>Period</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="112"/>
        <source>Not running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="116"/>
        <source>Use this model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="119"/>
        <source>Make the latest fit the channel&apos;s active model and open the tuning page</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="137"/>
        <source>fit [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="137"/>
        <location filename="../ui/widgets/online_model_panel.cpp" line="147"/>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="137"/>
        <source>%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="138"/>
        <source>Online model: fit and DC gain over time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="140"/>
        <location filename="../ui/widgets/online_model_panel.cpp" line="144"/>
        <source>DC gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="143"/>
        <source>fit %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="147"/>
        <source>device time [s]</source>
        <translation type="unfinished">Gerätezeit [s]</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="147"/>
        <source>Re p [1/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="147"/>
        <source>1/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="148"/>
        <source>Online model: the dominant pole over time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="150"/>
        <source>Re p</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="175"/>
        <source>%1 (online)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="177"/>
        <source>the live record %1-%2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="187"/>
        <source>window skipped: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="209"/>
        <source>structure: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="230"/>
        <source>following channel %1: the first fit after %2 s of data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="239"/>
        <source>stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="258"/>
        <source>The window holds %1 of the active model&apos;s slowest time constant (%2 s); three or more pin its DC gain and poles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="266"/>
        <source>t = %1 s: fit %2 %, DC gain %3 counts/code, slowest pole %4%5%6i 1/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="297"/>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="304"/>
        <source>Stop excitation</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::ParameterForm</name>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="33"/>
        <source>
Range %1 .. %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="38"/>
        <source>
Default %1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="47"/>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="60"/>
        <source>Choose a file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="64"/>
        <source>Model file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="64"/>
        <source>JSON (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::ResultView</name>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="170"/>
        <source>No result yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="202"/>
        <source>Warnings: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="211"/>
        <source>&lt;b&gt;Zero position %1&lt;/b&gt; (%2 counts), std %3, drift %4 (%5 over the run)%6 — %7 samples in %8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="213"/>
        <location filename="../ui/pages/result_view.cpp" line="215"/>
        <location filename="../ui/pages/result_view.cpp" line="217"/>
        <location filename="../ui/pages/result_view.cpp" line="223"/>
        <location filename="../ui/pages/result_view.cpp" line="417"/>
        <source>nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="216"/>
        <source>nm/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="219"/>
        <source> &lt;span style=&apos;color:#b06000&apos;&gt;drift warning&lt;/span&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="222"/>
        <location filename="../ui/pages/result_view.cpp" line="223"/>
        <location filename="../ui/pages/result_view.cpp" line="302"/>
        <location filename="../ui/pages/result_view.cpp" line="305"/>
        <location filename="../ui/pages/result_view.cpp" line="306"/>
        <location filename="../ui/pages/result_view.cpp" line="325"/>
        <location filename="../ui/pages/result_view.cpp" line="402"/>
        <location filename="../ui/pages/result_view.cpp" line="417"/>
        <location filename="../ui/pages/result_view.cpp" line="430"/>
        <location filename="../ui/pages/result_view.cpp" line="451"/>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="223"/>
        <location filename="../ui/pages/result_view.cpp" line="306"/>
        <location filename="../ui/pages/result_view.cpp" line="325"/>
        <location filename="../ui/pages/result_view.cpp" line="417"/>
        <location filename="../ui/pages/result_view.cpp" line="430"/>
        <location filename="../ui/pages/result_view.cpp" line="451"/>
        <source>time from the start [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="223"/>
        <location filename="../ui/pages/result_view.cpp" line="417"/>
        <source>displacement [nm]</source>
        <translation type="unfinished">Auslenkung [nm]</translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="229"/>
        <source>readings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="238"/>
        <source>&lt;b&gt;y = %1&lt;/b&gt; (counts against DAC code u, eq. (2)), R² %2, RMSE %3 counts; hysteresis &lt;b&gt;%4% of range&lt;/b&gt;; %5 levels of %6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="261"/>
        <location filename="../ui/pages/result_view.cpp" line="281"/>
        <location filename="../ui/pages/result_view.cpp" line="325"/>
        <location filename="../ui/pages/result_view.cpp" line="430"/>
        <source>output [V]</source>
        <translation type="unfinished">Ausgang [V]</translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="261"/>
        <location filename="../ui/pages/result_view.cpp" line="306"/>
        <location filename="../ui/pages/result_view.cpp" line="451"/>
        <source>sensor [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="261"/>
        <location filename="../ui/pages/result_view.cpp" line="281"/>
        <location filename="../ui/pages/result_view.cpp" line="325"/>
        <location filename="../ui/pages/result_view.cpp" line="430"/>
        <source>V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="261"/>
        <location filename="../ui/pages/result_view.cpp" line="281"/>
        <location filename="../ui/pages/result_view.cpp" line="306"/>
        <location filename="../ui/pages/result_view.cpp" line="352"/>
        <location filename="../ui/pages/result_view.cpp" line="355"/>
        <location filename="../ui/pages/result_view.cpp" line="402"/>
        <location filename="../ui/pages/result_view.cpp" line="451"/>
        <source>counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="268"/>
        <location filename="../ui/pages/result_view.cpp" line="269"/>
        <location filename="../ui/pages/result_view.cpp" line="282"/>
        <source>ascending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="270"/>
        <location filename="../ui/pages/result_view.cpp" line="271"/>
        <location filename="../ui/pages/result_view.cpp" line="283"/>
        <source>descending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="279"/>
        <source>fit (eq. 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="281"/>
        <source>residual [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="294"/>
        <source>Step %1 → %2 DAC codes: %3 → %4 counts, static gain &lt;b&gt;%5 counts/code&lt;/b&gt;; settling (%6% band) &lt;b&gt;%7&lt;/b&gt;%8; %9 samples at %10</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="303"/>
        <source> (not settled before the end of the record)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="315"/>
        <source>response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="320"/>
        <source>step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="322"/>
        <source>settled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="326"/>
        <location filename="../ui/pages/result_view.cpp" line="436"/>
        <source>output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="330"/>
        <source>Worst error &lt;b&gt;%1% of range&lt;/b&gt; (eqs. (8)-(9)) over %2 targets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="349"/>
        <location filename="../ui/pages/result_view.cpp" line="352"/>
        <location filename="../ui/pages/result_view.cpp" line="355"/>
        <source>target [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="349"/>
        <source>input [code]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="349"/>
        <source>measured [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="350"/>
        <source>error [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="350"/>
        <location filename="../ui/pages/result_view.cpp" line="355"/>
        <source>error [% of range]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="352"/>
        <source>output [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="353"/>
        <source>target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="354"/>
        <location filename="../ui/pages/result_view.cpp" line="398"/>
        <location filename="../ui/pages/result_view.cpp" line="411"/>
        <location filename="../ui/pages/result_view.cpp" line="428"/>
        <source>measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="355"/>
        <source>%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="356"/>
        <source>error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="369"/>
        <source>PID Kp %1, Ki %2, Kd %3, N %4 on the device; prediction off by &lt;b&gt;%5 nm RMS&lt;/b&gt; (max %6 nm); model: %7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="398"/>
        <source>figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="398"/>
        <location filename="../ui/pages/result_view.cpp" line="413"/>
        <source>predicted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="401"/>
        <source>time from the reference start [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="402"/>
        <source>position about rest [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="409"/>
        <source>reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="427"/>
        <source>setpoint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="449"/>
        <source>The stored table cannot be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="457"/>
        <source>recorded</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::RunsModel</name>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="49"/>
        <source>partial: %1 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="51"/>
        <source>zero %1 nm, std %2 nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="53"/>
        <source>slope %1, hysteresis %2%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="62"/>
        <source>gain %1 counts/code, settling %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="65"/>
        <source>worst error %1% of range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="69"/>
        <source>settling %1 s (predicted %2 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="75"/>
        <source>tracking RMS %1%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="83"/>
        <source>no stable model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="84"/>
        <source>recommends %1p%2z%3, fit %4%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="127"/>
        <source> (crash)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="134"/>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="147"/>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="149"/>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="151"/>
        <source>Channel</source>
        <translation type="unfinished">Kanal</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="153"/>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="155"/>
        <source>Started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="157"/>
        <source>Duration (wall)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="159"/>
        <source>Result</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::SessionPage</name>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="38"/>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="40"/>
        <location filename="../ui/pages/session_page.cpp" line="46"/>
        <source>all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="44"/>
        <source>Channel</source>
        <translation type="unfinished">Kanal</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="51"/>
        <source>Use for Verify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="52"/>
        <source>Invert this sweep&apos;s fit on the Verify page</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="53"/>
        <source>Export run…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="55"/>
        <source>The run&apos;s samples as CSV (with a .meta.json sidecar) and the run as JSON</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="175"/>
        <source>Export run %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="177"/>
        <source>CSV (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="183"/>
        <source>exported %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="111"/>
        <source>Session &lt;b&gt;%1&lt;/b&gt; — %2 runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="114"/>
        <source>No session open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="145"/>
        <source>Select a run to see it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="148"/>
        <source>run %1: %2, %3
started %4
device %5
software %6
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="154"/>
        <source>message: %1
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="157"/>
        <source>INTERRUPTED: the program or the machine stopped during this run; its data up to then is kept.
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="159"/>
        <source>
parameters
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="166"/>
        <source>No result stored (%1); %2 samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="192"/>
        <source>no session is open</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::TuningPage</name>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="129"/>
        <location filename="../ui/pages/tuning_page.cpp" line="415"/>
        <source>the paper&apos;s eq. (1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="162"/>
        <source>Model (DAC codes → sensor counts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="174"/>
        <source>NUM/DEN[:DELAY], coefficients highest power of s first, e.g. -0.024,5.7117e-4/1,0.0277,4.3183e-4 (Enter uses it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="176"/>
        <source>Model as NUM/DEN</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="177"/>
        <source>G(&amp;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="179"/>
        <source>Active model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="180"/>
        <source>The channel&apos;s model chosen on the identification page</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="181"/>
        <source>Eq. (1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="182"/>
        <source>The paper&apos;s identified model, eq. (1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="190"/>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="192"/>
        <source>The sample time the prediction&apos;s discrete PID runs at (the paper&apos;s 10 ms; the virtual PC/104&apos;s servo runs at 1 ms, which changes the figures of eq. (1)&apos;s slow loop by less than 1%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="195"/>
        <source>Sample &amp;time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="200"/>
        <source> V</source>
        <translation type="unfinished"> V</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="202"/>
        <source>The output before the step: with 0-150 V it sets how far the PID can push up and down (the device&apos;s output limits)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="204"/>
        <source>Rest &amp;output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="209"/>
        <source> nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="210"/>
        <source>The setpoint step predicted and run by &quot;Run closed-loop step&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="211"/>
        <source>Ste&amp;p</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="215"/>
        <source>Gains (codes per count, s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="217"/>
        <source>K&amp;p</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="217"/>
        <source>K&amp;i</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="217"/>
        <source>K&amp;d</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="218"/>
        <source>&amp;N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="220"/>
        <source>Proportional gain, codes per count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="221"/>
        <source>Integral gain, codes per count and second</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="222"/>
        <source>Derivative gain, codes s per count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="223"/>
        <source>Derivative filter corner, rad/s: D(s) = Kd s / (1 + s/N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="236"/>
        <source>%1, logarithmic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="257"/>
        <source>Advanced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="275"/>
        <source>Setpoint weight of P: kp (b r - y); 1 = the error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="277"/>
        <source>Setpoint weight of D: 1 = the error (the paper&apos;s C(s)), 0 = the derivative of the measurement only (no kick on a setpoint step)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="279"/>
        <source>&amp;b (P weight)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="280"/>
        <source>&amp;c (D weight)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="282"/>
        <source>back-calculation (the device&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="284"/>
        <source>clamping (prediction only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="285"/>
        <source>none (prediction only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="287"/>
        <source>The device&apos;s servo integrates with back-calculation; the other choices show what it buys</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="290"/>
        <source>Anti-&amp;windup</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="300"/>
        <source>Automatic tuning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="304"/>
        <source>The paper&apos;s gains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="305"/>
        <source>Phase margin (pm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="306"/>
        <source>Least ITAE (itae)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="307"/>
        <source>SIMC PI (simc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="309"/>
        <source>&amp;Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="321"/>
        <source> °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="321"/>
        <source>pm: the phase margin to meet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="322"/>
        <location filename="../ui/pages/tuning_page.cpp" line="328"/>
        <source> %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="323"/>
        <source>itae: the largest overshoot allowed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="325"/>
        <source>pm, itae: the largest sensitivity peak allowed (1.0 = the method&apos;s own default: 1.8 for pm, 1.6 for itae)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="327"/>
        <source>auto</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="329"/>
        <source>itae: the largest inverse response (the RHP zero&apos;s dip) allowed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="331"/>
        <source>PM ≥</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="333"/>
        <source>OS ≤</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="335"/>
        <source>Ms ≤</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="337"/>
        <source>US ≤</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="340"/>
        <source>&amp;Tune</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="342"/>
        <source>Fill the gains with the method&apos;s design for the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="352"/>
        <source>Baseline: the paper&apos;s gains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="353"/>
        <source>Baseline: the applied gains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="354"/>
        <source>What the prediction is compared with</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="355"/>
        <source>&amp;Apply to device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="358"/>
        <source>Send the gains to the channel&apos;s servo, bumpless (Ctrl+Shift+A)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="359"/>
        <source>Re&amp;vert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="360"/>
        <source>Back to the gains the device runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="361"/>
        <source>&amp;Run closed-loop step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="364"/>
        <source>The closed-loop test with these gains; the measured response is drawn over the prediction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="402"/>
        <source>model: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="404"/>
        <source>model: it must have fewer zeros than poles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="405"/>
        <source>typed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="409"/>
        <source>channel %1 has no active model yet: identify one and press &quot;Use for control&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="436"/>
        <source>y [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="436"/>
        <location filename="../ui/pages/tuning_page.cpp" line="440"/>
        <location filename="../ui/pages/tuning_page.cpp" line="750"/>
        <location filename="../ui/pages/tuning_page.cpp" line="753"/>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="436"/>
        <source>counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="437"/>
        <source>Predicted closed-loop step response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="440"/>
        <source>time from the step [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="440"/>
        <source>u [codes]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="440"/>
        <source>codes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="441"/>
        <source>Predicted controller output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="446"/>
        <source>setpoint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="448"/>
        <location filename="../ui/pages/tuning_page.cpp" line="451"/>
        <source>baseline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="449"/>
        <location filename="../ui/pages/tuning_page.cpp" line="452"/>
        <source>predicted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="450"/>
        <location filename="../ui/pages/tuning_page.cpp" line="453"/>
        <source>measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="457"/>
        <source>Closed-loop step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="464"/>
        <source>|L| [dB]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="464"/>
        <location filename="../ui/pages/tuning_page.cpp" line="467"/>
        <location filename="../ui/pages/tuning_page.cpp" line="498"/>
        <source>rad/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="464"/>
        <location filename="../ui/pages/tuning_page.cpp" line="498"/>
        <location filename="../ui/pages/tuning_page.cpp" line="756"/>
        <source>dB</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="465"/>
        <source>Loop gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="467"/>
        <location filename="../ui/pages/tuning_page.cpp" line="498"/>
        <source>frequency [rad/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="467"/>
        <source>arg L [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="467"/>
        <location filename="../ui/pages/tuning_page.cpp" line="757"/>
        <source>°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="468"/>
        <source>Loop phase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="474"/>
        <source>|L|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="475"/>
        <source>arg L</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="495"/>
        <source>Loop Bode (GM, PM)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="498"/>
        <source>|S| [dB]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="499"/>
        <source>Sensitivity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="502"/>
        <source>|S|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="508"/>
        <source>Sensitivity |S| (Ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="513"/>
        <source>Predicted and measured figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="514"/>
        <source>Predicted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="514"/>
        <source>Baseline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="514"/>
        <location filename="../ui/pages/tuning_page.cpp" line="785"/>
        <source>Measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="516"/>
        <source>Rise 10-90%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="516"/>
        <source>Overshoot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="516"/>
        <source>Undershoot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="516"/>
        <source>Settling 2%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="516"/>
        <source>IAE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="517"/>
        <source>Peak u</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="517"/>
        <source>Gain margin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="517"/>
        <source>Phase margin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="517"/>
        <source>Ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="517"/>
        <source>Stable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="530"/>
        <source>Trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="530"/>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="530"/>
        <source>Kp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="530"/>
        <source>Ki</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="530"/>
        <source>Kd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="531"/>
        <source>Settling pred.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="531"/>
        <source>Settling meas.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="534"/>
        <source>PID trials of the channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="547"/>
        <source>&amp;Back to this trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="548"/>
        <source>Put the selected trial&apos;s gains in the fields</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="604"/>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2&lt;br&gt;DC gain %3 counts/code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="617"/>
        <source>%1 from %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="714"/>
        <source>baseline (applied)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="715"/>
        <source>baseline (paper)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="728"/>
        <source>GM %1 dB</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="731"/>
        <source>PM %1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="734"/>
        <source>Ms %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="751"/>
        <location filename="../ui/pages/tuning_page.cpp" line="752"/>
        <source>%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="759"/>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="759"/>
        <source>NO</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="784"/>
        <source>Trial %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="807"/>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;No prediction: %1&lt;/span&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="811"/>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;&lt;b&gt;Unstable loop&lt;/b&gt;: these gains cannot be applied&lt;/span&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="814"/>
        <source>The device&apos;s gains are not known yet (not connected)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="816"/>
        <source>&lt;b&gt;Edited&lt;/b&gt;: not applied yet (highlighted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="818"/>
        <source>The device runs these gains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="850"/>
        <source>tuning (%1)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="856"/>
        <source>%1 found no design: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="864"/>
        <source>%1: settling %2 s, overshoot %3%, Ms %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="875"/>
        <source>tuning failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="886"/>
        <source>an unstable loop is not applied</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="890"/>
        <source>not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="907"/>
        <location filename="../ui/pages/tuning_page.cpp" line="1015"/>
        <source>applied</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="907"/>
        <source>applied; %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="910"/>
        <source>not applied: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="922"/>
        <source>an unstable loop is not run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="949"/>
        <source>closed-loop step of %1 nm running (%2 s)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="977"/>
        <source>closed-loop step done: settling %1 s measured, %2 s predicted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="985"/>
        <source>the closed-loop step did not complete: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="1015"/>
        <source>step run %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
