<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/report.cpp" line="172"/>
        <source>(no run reached a device)</source>
        <translation>（没有任何运行连接到设备）</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="156"/>
        <source>PiezoDesk session report</source>
        <translation>PiezoDesk 会话报告</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="173"/>
        <source>&lt;h1&gt;PiezoDesk session report&lt;/h1&gt;</source>
        <translation>&lt;h1&gt;PiezoDesk 会话报告&lt;/h1&gt;</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="179"/>
        <source>Session</source>
        <translation>会话</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="179"/>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="181"/>
        <source>Written</source>
        <translation>生成于</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="182"/>
        <source>Software</source>
        <translation>软件</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="183"/>
        <source>Runs</source>
        <translation>运行</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="185"/>
        <source>&lt;h2&gt;Runs&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;运行&lt;/h2&gt;</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="187"/>
        <source>run</source>
        <translation>运行</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="187"/>
        <source>kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="187"/>
        <source>channel</source>
        <translation>通道</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="188"/>
        <source>status</source>
        <translation>状态</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="188"/>
        <source>started</source>
        <translation>开始</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="188"/>
        <source>result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="214"/>
        <source>Parameters of run %1</source>
        <translation>运行 %1 的参数</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="229"/>
        <source>Warnings: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="207"/>
        <source>Figure %1: %2</source>
        <translation>图 %1：%2</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="80"/>
        <source>parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="80"/>
        <location filename="../ui/report.cpp" line="81"/>
        <source>value</source>
        <translation>值</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="257"/>
        <source>Model for control:</source>
        <translation>控制所用模型：</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="258"/>
        <source>none chosen (eq. (1) at eq. (2)&apos;s gain)</source>
        <translation>未选择（采用式 (1)，增益取式 (2)）</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="261"/>
        <source>&lt;h3&gt;PID trials, newest first&lt;/h3&gt;</source>
        <translation>&lt;h3&gt;PID 试验（最新在前）&lt;/h3&gt;</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="291"/>
        <location filename="../ui/report.cpp" line="322"/>
        <source>%1: the report could not be written</source>
        <translation>%1：无法写入报告</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="314"/>
        <source>PiezoDesk session report — %1</source>
        <translation>PiezoDesk 会话报告 — %1</translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="317"/>
        <source>page %1 of %2</source>
        <translation>第 %1 页，共 %2 页</translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="232"/>
        <source>%1 against %2</source>
        <translation>%1 随 %2 变化</translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="293"/>
        <source>%1: the file name must end in .png, .svg or .pdf</source>
        <translation>%1：文件名必须以 .png、.svg 或 .pdf 结尾</translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="298"/>
        <source>plot size %1 x %2 mm: each side must be 10..2000 mm</source>
        <translation>图的尺寸 %1 x %2 mm：每边必须在 10..2000 mm 之间</translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="308"/>
        <source>%1 could not be written</source>
        <translation>无法写入 %1</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="34"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="160"/>
        <source>channel %1: %2 V is outside 0..150 V</source>
        <translation>通道 %1：%2 V 超出 0..150 V 范围</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="167"/>
        <source>channel %1: DAC code %2 is outside 0..65535</source>
        <translation>通道 %1：DAC 码 %2 超出 0..65535 范围</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="174"/>
        <source>channel %1: slew %2 V/s is outside (0, 1e6]</source>
        <translation>通道 %1：压摆率 %2 V/s 超出 (0, 1e6] 范围</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="239"/>
        <source>overview of %1 channels: 1..%2</source>
        <translation>%1 个通道的概览：1..%2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="277"/>
        <source>channel %1: %2</source>
        <translation>通道 %1：%2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="279"/>
        <source>channel %1: setpoint weights b and c must lie in 0..1, not %2 and %3</source>
        <translation>通道 %1：设定值权重 b 和 c 必须在 0..1 之间，而不是 %2 和 %3</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="311"/>
        <source>channel %1: reference path refused: %2</source>
        <translation>通道 %1：参考路径被拒绝：%2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="330"/>
        <source>channel %1: the reference path could not be read back: %2</source>
        <translation>通道 %1：无法读回参考路径：%2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="335"/>
        <source>channel %1: the device reads back another reference path than was sent</source>
        <translation>通道 %1：设备读回的参考路径与发送的不一致</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="377"/>
        <source>channel %1: setpoint is not a number</source>
        <translation>通道 %1：设定值不是数字</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="394"/>
        <source>channel %1: target %2 nm is not a position within +-1 mm</source>
        <translation>通道 %1：目标 %2 nm 不是 ±1 mm 以内的位置</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="420"/>
        <source>channel %1: velocity %2 nm/s outside 0..1e7 nm/s</source>
        <translation>通道 %1：速度 %2 nm/s 超出 0..1e7 nm/s</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="424"/>
        <source>channel %1: acceleration %2 nm/s² outside 0..1e9</source>
        <translation>通道 %1：加速度 %2 nm/s² 超出 0..1e9</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="429"/>
        <source>channel %1: on-target window must be 0..1e5 nm and its time 0..3600 s</source>
        <translation>通道 %1：到位窗口须为 0..1e5 nm，其时间须为 0..3600 s</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="434"/>
        <location filename="../core/device/controller.cpp" line="491"/>
        <source>channel %1: limits %2..%3 nm: need min &lt; max within +-1 mm</source>
        <translation>通道 %1：限位 %2..%3 nm：须满足最小值 &lt; 最大值且在 ±1 mm 以内</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="502"/>
        <location filename="../core/device/controller.cpp" line="516"/>
        <location filename="../core/device/controller.cpp" line="522"/>
        <location filename="../core/device/controller.cpp" line="535"/>
        <source>manipulator %1: 1..%2</source>
        <translation>操纵器 %1：1..%2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="505"/>
        <source>manipulator %1: target %2 nm is not a position within +-1 mm</source>
        <translation>操纵器 %1：目标 %2 nm 不是 ±1 mm 以内的位置</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="546"/>
        <location filename="../core/device/controller.cpp" line="553"/>
        <location filename="../core/device/controller.cpp" line="580"/>
        <source>register %1: 0..%2</source>
        <translation>寄存器 %1：0..%2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="601"/>
        <source>channel %1: hysteresis model: %2</source>
        <translation>通道 %1：迟滞模型：%2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="615"/>
        <source>channel %1: the device holds a different hysteresis model than was sent (read back &apos;%2&apos;)</source>
        <translation>通道 %1：设备中的迟滞模型与发送的不同（回读 &apos;%2&apos;）</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="645"/>
        <source>channel %1: position is not a number</source>
        <translation>通道 %1：位置不是数字</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="679"/>
        <location filename="../core/device/controller.cpp" line="719"/>
        <source>channel %1: the increment must be &gt; 0</source>
        <translation>通道 %1：增量必须 &gt; 0</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="686"/>
        <location filename="../core/device/controller.cpp" line="726"/>
        <source>channel %1: at least one cycle</source>
        <translation>通道 %1：至少需要一个周期</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="752"/>
        <source>coarse axis %1 does not exist: the axes are 1..%2 (M1 X ... M4 Z)</source>
        <translation>粗调轴 %1 不存在：轴的编号为 1..%2（M1 X ... M4 Z）</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="778"/>
        <source>coarse axis %1: %2 steps are more than one run makes (at most %3 either way)</source>
        <translation>粗调轴 %1：%2 步超出一次运行的步数（每个方向最多 %3 步）</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="833"/>
        <source>coarse axis %1: %2 Hz is not a step frequency (at least %3 Hz, at most half the servo rate)</source>
        <translation>粗调轴 %1：%2 Hz 不是有效的步进频率（至少 %3 Hz，至多为伺服频率的一半）</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="847"/>
        <source>coarse axis %1: %2 V is outside 0..150 V</source>
        <translation>粗调轴 %1：%2 V 超出 0..150 V</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="910"/>
        <source>coarse axis %1: this controller has no simulator-only true position (SIM:COAR:TRUE?): %2</source>
        <translation>粗调轴 %1：此控制器没有仅模拟器才有的真实位置（SIM:COAR:TRUE?）：%2</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="919"/>
        <source>recorder decimation must be &gt;= 1</source>
        <translation>记录器抽取因子必须 &gt;= 1</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="933"/>
        <source>record limit %1 outside 1..20000</source>
        <translation>记录数上限 %1 超出 1..20000 范围</translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="947"/>
        <source>watchdog must be 0 (off) to 3600 s</source>
        <translation>看门狗必须为 0（关闭）到 3600 s</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="37"/>
        <source>the window holds %1 samples; at least %2 are needed</source>
        <translation>窗口内有 %1 个样本；至少需要 %2 个</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="70"/>
        <source>the window spans a gap in the record (a new trace segment starts at %1 s): fits resume when a whole window follows it</source>
        <translation>窗口跨越了记录中的间隙（新的曲线段从 %1 s 开始）：待其后有完整窗口的数据时恢复拟合</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="79"/>
        <source>the window is not evenly sampled: the step at %1 s is %2 s against the sample time %3 s (the record rate changed)</source>
        <translation>窗口内采样不均匀：%1 s 处的步长为 %2 s，而采样时间为 %3 s（记录速率已改变）</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="92"/>
        <source>the input is constant over the window (%1 V): excite the channel (staircase or sine)</source>
        <translation>窗口内输入恒定（%1 V）：请激励该通道（阶梯或正弦）</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="43"/>
        <source>closed</source>
        <translation>闭环</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="45"/>
        <source>open, PI inverse</source>
        <translation>开环，PI 逆</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="49"/>
        <source>open</source>
        <translation>开环</translation>
    </message>
</context>
<context>
    <name>SaturationText</name>
    <message>
        <location filename="../core/control/closed_loop.cpp" line="206"/>
        <source>saturates at both limits</source>
        <translation>在两端限值处饱和</translation>
    </message>
    <message>
        <location filename="../core/control/closed_loop.cpp" line="207"/>
        <source>saturates at the upper limit</source>
        <translation>在上限处饱和</translation>
    </message>
    <message>
        <location filename="../core/control/closed_loop.cpp" line="208"/>
        <source>saturates at the lower limit</source>
        <translation>在下限处饱和</translation>
    </message>
    <message>
        <location filename="../core/control/closed_loop.cpp" line="209"/>
        <source>saturates in the slew limit</source>
        <translation>在斜率限制处饱和</translation>
    </message>
    <message>
        <location filename="../core/control/closed_loop.cpp" line="213"/>
        <source>%1 from %2 s to %3 s (%4 s in all)</source>
        <translation>%1，从 %2 秒到 %3 秒（共 %4 秒）</translation>
    </message>
    <message>
        <location filename="../core/control/closed_loop.cpp" line="215"/>
        <source>%1 (%2 s in all)</source>
        <translation>%1（共 %2 秒）</translation>
    </message>
</context>
<context>
    <name>piezo::control::Tuning</name>
    <message>
        <location filename="../core/control/tuning.cpp" line="477"/>
        <source>%1 (%2 codes below, %3 above the rest output)</source>
        <translation>%1（静止输出以下 %2 个码值，以上 %3 个）</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="537"/>
        <source>the paper&apos;s gains, section IV-C</source>
        <translation>论文的增益，第 IV-C 节</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="556"/>
        <source>SIMC PI on K = %1, τ = %2 s, θ = %3 s, τc = θ</source>
        <translation>SIMC PI：K = %1，τ = %2 秒，θ = %3 秒，τc = θ</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="617"/>
        <source>widest crossover with PM &gt;= %1° and Ms &lt;= %2</source>
        <translation>相位裕度 &gt;= %1° 且 Ms &lt;= %2 时的最宽穿越频率</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="654"/>
        <source>overshoot &lt;= %1 %, undershoot &lt;= %2 % and Ms &lt;= %3</source>
        <translation>超调 &lt;= %1 %，下冲 &lt;= %2 % 且 Ms &lt;= %3</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="656"/>
        <source>overshoot &lt;= %1 % and Ms &lt;= %2</source>
        <translation>超调 &lt;= %1 % 且 Ms &lt;= %2</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="681"/>
        <source>min ITAE with %1</source>
        <translation>最小 ITAE，约束：%1</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="758"/>
        <source>input within %1..%2 x its final change (the range from the rest output, and once risen no lower than the stack comes back to through its hysteresis)</source>
        <translation>输入在其最终变化量的 %1..%2 倍之内（自静止输出起的范围；上升之后不低于叠堆经迟滞所能回到之处）</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="764"/>
        <source>input within %1..%2 x its final change (the range from the rest output)</source>
        <translation>输入在其最终变化量的 %1..%2 倍之内（自静止输出起的范围）</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="768"/>
        <source>input &lt;= %1 x its final value</source>
        <translation>输入 &lt;= 其最终值的 %1 倍</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="771"/>
        <source>feedback: min IAE of a load step with Ms &lt;= %1; reference: %2 impulses on a %3 s grid, undershoot &lt;= %4 %, overshoot &lt;= %5 %, %6</source>
        <translation>反馈：Ms &lt;= %1 时负载阶跃的最小 IAE；参考：%3 秒网格上的 %2 个脉冲，下冲 &lt;= %4 %，超调 &lt;= %5 %，%6</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="781"/>
        <source>within the range no reference path settles at the pace of the bound; the best in range settles in %1 s</source>
        <translation>在范围内没有参考路径能按界限的速度稳定；范围内最优者在 %1 秒内稳定</translation>
    </message>
    <message>
        <location filename="../core/control/tuning.cpp" line="788"/>
        <source>within the range no reference path keeps the undershoot &lt;= %1 %; the best in range dips %2 % and settles in %3 s</source>
        <translation>在范围内没有参考路径能使下冲 &lt;= %1 %；范围内最优者下冲 %2 %，在 %3 秒内稳定</translation>
    </message>
</context>
<context>
    <name>piezo::device::DeviceClient</name>
    <message>
        <location filename="../core/device/device_client.cpp" line="72"/>
        <source>cannot connect to %1: %2</source>
        <translation>无法连接到 %1：%2</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="80"/>
        <source>%1 did not identify itself: %2</source>
        <translation>%1 未返回身份标识：%2</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="86"/>
        <source>reconnected to %1</source>
        <translation>已重新连接到 %1</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="111"/>
        <source>disconnected</source>
        <translation>已断开</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="154"/>
        <source>not connected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="177"/>
        <source>unexpected data from the controller ignored</source>
        <translation>已忽略来自控制器的意外数据</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="188"/>
        <source>malformed binary block</source>
        <translation>二进制数据块格式错误</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="206"/>
        <source>%1: the controller gave no verdict (not authenticated?)</source>
        <translation>%1：控制器未给出结论（未认证？）</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="220"/>
        <source>controller: %1 (event %2)</source>
        <translation>控制器：%1（事件 %2）</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="224"/>
        <source>%1 refused: %2</source>
        <translation>%1 被拒绝：%2</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="230"/>
        <source>%1: unexpected verdict &apos;%2&apos;</source>
        <translation>%1：意外的结论“%2”</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="241"/>
        <source>no answer to &apos;%1&apos; within %2 ms</source>
        <translation>%2 ms 内未收到对“%1”的应答</translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="257"/>
        <source>link to %1 lost: %2</source>
        <translation>到 %1 的链路中断：%2</translation>
    </message>
</context>
<context>
    <name>piezo::device::RecorderStream</name>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="96"/>
        <source>cannot read the servo rate: %1</source>
        <translation>无法读取伺服频率：%1</translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="106"/>
        <source>cannot start the recorder: %1</source>
        <translation>无法启动记录器：%1</translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="119"/>
        <source>cannot read channel %1&apos;s calibration: %2</source>
        <translation>无法读取通道 %1 的标定：%2</translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="201"/>
        <source>recorder read of channel %1 failed: %2</source>
        <translation>读取通道 %1 的记录器失败：%2</translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="206"/>
        <source>malformed recorder block from channel %1</source>
        <translation>来自通道 %1 的记录器数据块格式错误</translation>
    </message>
</context>
<context>
    <name>piezo::experiment</name>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="165"/>
        <source>Samples</source>
        <translation>采样数</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="166"/>
        <source>Readings averaged into the zero position (paper, section II: 100).</source>
        <translation>平均得到零位的读数个数（论文第 II 节：100）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="167"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="288"/>
        <source>Period</source>
        <translation>周期</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="168"/>
        <source>Time between readings (paper, section II: every 50 ms).</source>
        <translation>两次读数之间的时间（论文第 II 节：每 50 ms）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="169"/>
        <source>Drift warning</source>
        <translation>漂移警告</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="170"/>
        <source>Warn when the position drifts by more than this during initialization (the paper gives no figure).</source>
        <translation>初始化期间位置漂移超过此值时发出警告（论文未给出数值）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="172"/>
        <source>Watch for rest</source>
        <translation>等待静止</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="173"/>
        <source>When the readings drift, keep reading up to this long to measure when the stack came to rest (the wait it needed); 0: stop at the warning.</source>
        <translation>读数漂移时，最多继续读取这么长时间，以测出堆叠何时静止（所需的等待时间）；0：在警告时停止。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="181"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="211"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="292"/>
        <source>From</source>
        <translation>起始</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="182"/>
        <source>Output before the step (0-150 V).</source>
        <translation>阶跃前的输出（0-150 V）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="183"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="213"/>
        <source>To</source>
        <translation>终止</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="184"/>
        <source>Output after the step; the paper gives no level: half the range.</source>
        <translation>阶跃后的输出；论文未给出幅值：取量程的一半。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="185"/>
        <source>Max duration</source>
        <translation>最长时长</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="186"/>
        <source>The record ends when the response settles or after this time (eq. (1) settles in about 322 s).</source>
        <translation>响应稳定后或到达此时间时记录结束（式 (1) 约 322 s 后稳定）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="188"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="301"/>
        <source>Sample time</source>
        <translation>采样时间</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="189"/>
        <source>One record every sample time (paper, section II: 10 ms).</source>
        <translation>每个采样时间记录一次（论文第 II 节：10 ms）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="190"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="297"/>
        <source>Before the step</source>
        <translation>阶跃前时长</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="191"/>
        <source>Time at the first level before the step, for the offset.</source>
        <translation>阶跃前在第一个电平上停留的时间，用于确定偏置。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="192"/>
        <source>Settling window</source>
        <translation>稳定判定窗口</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="193"/>
        <source>Moving-average window of the settling detector.</source>
        <translation>稳定检测器的滑动平均窗口。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="194"/>
        <source>Settling hold</source>
        <translation>稳定保持时间</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="195"/>
        <source>The average must stay in the band this long to count as settled.</source>
        <translation>平均值须在误差带内保持这么长时间才算稳定。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="196"/>
        <source>Settling band</source>
        <translation>稳定误差带</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="197"/>
        <source>Settling band as a fraction of the step (0.02 = 2%).</source>
        <translation>稳定误差带，以阶跃幅值的比例表示（0.02 = 2%）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="348"/>
        <source>Initialization</source>
        <translation>初始化</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="349"/>
        <source>0 V, read the displacement every 50 ms 100 times and average: the zero position (paper, section II).</source>
        <translation>0 V 下每 50 ms 读取一次位移，共 100 次并取平均：即零位（论文第 II 节）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="355"/>
        <source>Steady-state sweep</source>
        <translation>稳态扫描</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="356"/>
        <source>A staircase over the voltage range run by the device, each level averaged: the static curve of eq. (2) and the hysteresis loop of Fig. 5.</source>
        <translation>由设备执行的覆盖电压范围的阶梯信号，每个电平取平均：得到式 (2) 的静态曲线和图 5 的迟滞回线。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="212"/>
        <source>First level (0-150 V).</source>
        <translation>第一个电平（0-150 V）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="214"/>
        <source>Last level (0-150 V).</source>
        <translation>最后一个电平（0-150 V）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="215"/>
        <source>Increment</source>
        <translation>增量</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="216"/>
        <source>Step between levels; the paper&apos;s 2.3 mV is one DAC code (a full sweep then has 65536 levels per branch). Use a few volts for a quick look.</source>
        <translation>相邻电平之间的步长；论文的 2.3 mV 即一个 DAC 码（完整扫描时每个分支有 65536 个电平）。快速查看时用几伏即可。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="218"/>
        <source>Dwell</source>
        <translation>驻留时间</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="219"/>
        <source>Time per level; its last half is averaged (the paper gives none).</source>
        <translation>每个电平的停留时间；取其后一半求平均（论文未给出）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="220"/>
        <source>Direction</source>
        <translation>方向</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="222"/>
        <source>updown sweeps up then down, which shows the hysteresis loop.</source>
        <translation>“先升后降”先向上扫描再向下扫描，可显示迟滞回线。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="199"/>
        <source>pi: through the PI model of the session&apos;s last up-down sweep, run on the device: from the displacement the sweep&apos;s line gives at From to the one at To; the record&apos;s input is the line&apos;s codes, the plant a compensated loop controls.</source>
        <translation>PI：经由会话中最后一次先升后降扫描的 PI 模型，在设备上运行：从扫描直线在“起始”处给出的位移到“终止”处的位移；记录的输入为直线的码值，即补偿后回路所控制的对象。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="204"/>
        <source>pi: the stack moves from rest to From&apos;s displacement first; the record starts this long after.</source>
        <translation>PI：压电堆先从静止移动到“起始”的位移；记录在此时长之后开始。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="362"/>
        <source>Step test</source>
        <translation>阶跃测试</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="363"/>
        <source>A voltage step run by the device, recorded every 10 ms until the response settles: the data TABLE I is identified from (paper, section III).</source>
        <translation>由设备执行的电压阶跃，每 10 ms 记录一次，直到响应稳定：表 I 据此数据辨识（论文第 III 节）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="369"/>
        <source>Open-loop verification</source>
        <translation>开环验证</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="370"/>
        <source>Each target displacement is turned into a voltage by the inverse of the static curve (eq. (7)), applied, and compared with what the stack reaches (eqs. (8)-(9)).</source>
        <translation>每个目标位移经静态曲线的逆（式 (7)）换算为电压，施加后与驱动器实际到达的位置比较（式 (8)-(9)）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="229"/>
        <source>Targets</source>
        <translation>目标值</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="230"/>
        <source>Target outputs in sensor counts, comma separated (the paper&apos;s 17779 and 57220).</source>
        <translation>以传感器计数表示的目标输出，逗号分隔（论文中为 17779 和 57220）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="232"/>
        <source>Sweep run</source>
        <translation>扫描运行</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="233"/>
        <source>The stored sweep whose fit is inverted; 0: the session&apos;s last completed sweep of the channel, else eq. (2).</source>
        <translation>对其拟合求逆的已存储扫描；0：会话中该通道最后一次完成的扫描，若无则用式 (2)。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="236"/>
        <source>Slope</source>
        <translation>斜率</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="237"/>
        <source>Eq. (2)&apos;s slope (1.3); given, it replaces the sweep&apos;s fit.</source>
        <translation>式 (2) 的斜率（1.3）；给定后替代扫描的拟合。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="239"/>
        <source>Intercept</source>
        <translation>截距</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="240"/>
        <source>Eq. (2)&apos;s intercept (-2634.6); given, it replaces the sweep&apos;s fit.</source>
        <translation>式 (2) 的截距（-2634.6）；给定后替代扫描的拟合。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="203"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="243"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="295"/>
        <source>Settle</source>
        <translation>稳定等待</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="244"/>
        <source>Wait after applying each input (eq. (1) settles in about 322 s).</source>
        <translation>施加每个输入后的等待时间（式 (1) 约 322 s 后稳定）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="245"/>
        <source>Average</source>
        <translation>平均时长</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="246"/>
        <source>Then average the output this long.</source>
        <translation>然后对输出取这么长时间的平均。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="198"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="247"/>
        <location filename="../core/experiment/parameter_specs.cpp" line="319"/>
        <source>Inverse</source>
        <translation>逆模型</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="248"/>
        <source>poly: the sweep&apos;s polynomial (eq. (7)), applied as DAC codes; pi: the Prandtl-Ishlinskii model of an up-down sweep, run on the device as its exact inverse.</source>
        <translation>多项式：扫描的多项式（式 (7)），以 DAC 码施加；PI：先升后降扫描的普朗特-伊什林斯基迟滞模型，由设备作为其精确逆模型运行。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="251"/>
        <source>Approach</source>
        <translation>趋近方式</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="253"/>
        <source>ascending: each target from the one below it (the paper&apos;s); alternate: from 0 V and from 150 V in turn.</source>
        <translation>自下而上：每个目标从其下方的目标趋近（论文的做法）；交替：轮流从 0 V 和 150 V 趋近。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="255"/>
        <source>Approach hold</source>
        <translation>趋近保持</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="256"/>
        <source>alternate: how long 0 V or 150 V is held before a target.</source>
        <translation>交替趋近时，在每个目标之前保持 0 V 或 150 V 的时间。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="377"/>
        <source>Closed-loop test</source>
        <translation>闭环测试</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="378"/>
        <source>The PID runs on the device against a reference; the measured response is compared with the simulation of the identified model (section IV-C, Fig. 6).</source>
        <translation>PID 在设备上针对参考信号运行；将实测响应与辨识模型的仿真进行比较（第 IV-C 节，图 6）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="263"/>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="264"/>
        <source>Proportional gain (the paper&apos;s 0.25).</source>
        <translation>比例增益（论文中为 0.25）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="265"/>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="266"/>
        <source>Integral gain (the paper&apos;s 0.005).</source>
        <translation>积分增益（论文中为 0.005）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="267"/>
        <source>Kd</source>
        <translation>Kd</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="268"/>
        <source>Derivative gain (the paper&apos;s 1).</source>
        <translation>微分增益（论文中为 1）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="269"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="270"/>
        <source>Derivative filter (the paper: any small filter).</source>
        <translation>微分滤波器（论文：任意小滤波器）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="271"/>
        <source>b</source>
        <translation>b</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="272"/>
        <source>Setpoint weight of the P term, 0..1 (1: the error).</source>
        <translation>P 项的设定值权重，0..1（1：误差）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="273"/>
        <source>c</source>
        <translation>c</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="274"/>
        <source>Setpoint weight of the D term, 0..1 (0: derivative on the measurement, the device&apos;s default; the tuning methods design for 1).</source>
        <translation>D 项的设定值权重，0..1（0：对测量值微分，即设备的默认值；各整定方法按 1 设计）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="276"/>
        <source>Reference</source>
        <translation>参考信号</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="278"/>
        <source>The reference the device&apos;s sequence generator runs.</source>
        <translation>设备序列发生器运行的参考信号。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="279"/>
        <source>Setpoint</source>
        <translation>设定值</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="280"/>
        <source>Step target; empty: the present position plus the step size.</source>
        <translation>阶跃目标；留空：当前位置加阶跃幅值。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="281"/>
        <source>Step size</source>
        <translation>阶跃幅值</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="282"/>
        <source>The step above the present position when no setpoint is given.</source>
        <translation>未给定设定值时，相对当前位置的阶跃量。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="283"/>
        <source>Amplitude</source>
        <translation>幅值</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="284"/>
        <source>Triangle: peak to peak; sine: peak.</source>
        <translation>三角波：峰峰值；正弦：峰值。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="285"/>
        <source>Offset</source>
        <translation>偏置</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="286"/>
        <source>Triangle: its minimum; sine: its centre; empty: the present position.</source>
        <translation>三角波：其最小值；正弦：其中心值；留空：当前位置。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="289"/>
        <source>Triangle and sine period.</source>
        <translation>三角波和正弦的周期。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="290"/>
        <source>Cycles</source>
        <translation>周期数</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="291"/>
        <source>Triangle and sine cycles.</source>
        <translation>三角波和正弦的周期数。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="293"/>
        <source>The loop closes at rest here (0: at 0 V): an undershoot needs room below the start.</source>
        <translation>回路在此处静止时闭合（0：在 0 V）：反向超调需要起点以下的余量。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="296"/>
        <source>From above 0 V: held this long in open loop first.</source>
        <translation>起始高于 0 V 时：先以开环保持此时长。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="298"/>
        <source>The loop holds the present position this long first.</source>
        <translation>闭环先保持当前位置这么长时间。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="299"/>
        <source>Duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="300"/>
        <source>Record after the step (the paper&apos;s loop settles in about 517 s).</source>
        <translation>阶跃后的记录时长（论文中的闭环约 517 s 后稳定）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="302"/>
        <source>One record every sample time.</source>
        <translation>每个采样时间记录一次。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="303"/>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="304"/>
        <source>The model the prediction simulates: NUM/DEN[:DELAY] or a file from piezoctl identify --format json (its recommended model); empty: eq. (1) at eq. (2)&apos;s gain.</source>
        <translation>预测所仿真的模型：NUM/DEN[:DELAY]，或由 piezoctl identify --format json 生成的文件（取其推荐模型）；留空：式 (1)，增益取式 (2) 的值。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="307"/>
        <source>Setpoint filter</source>
        <translation>设定值滤波器</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="308"/>
        <source>Reference path of a 2dof design, as piezoctl tune --method 2dof writes it: the setpoint filter Fr(s) as NUM/DEN[:DELAY], DC gain 1 (piezoctl simulate-pid --setpoint-filter). The device runs it for the step, and the prediction too. Empty: the PID alone.</source>
        <translation>2dof 设计的参考路径，即 piezoctl tune --method 2dof 的输出：设定值滤波器 Fr(s)，格式 NUM/DEN[:DELAY]，直流增益为 1（同 piezoctl simulate-pid --setpoint-filter）。设备在阶跃时运行它，预测也一样。留空：仅 PID。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="313"/>
        <source>The 2dof design&apos;s feedforward Fu(s) as NUM/DEN or a constant A/B, DAC codes per count, added to the PID&apos;s output (piezoctl simulate-pid --feedforward-filter).</source>
        <translation>2dof 设计的前馈 Fu(s)，格式 NUM/DEN 或常数 A/B，单位为 DAC 码/计数，叠加到 PID 的输出上（同 piezoctl simulate-pid --feedforward-filter）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="312"/>
        <source>Feedforward filter</source>
        <translation>前馈滤波器</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="316"/>
        <source>Impulses</source>
        <translation>脉冲</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="317"/>
        <source>The 2dof design&apos;s impulse shaper as T:A,T:A,... (seconds and amplitudes summing to 1); empty: the setpoint unshaped.</source>
        <translation>2dof 设计的脉冲整形器，格式 T:A,T:A,...（秒与幅值，幅值之和为 1）；留空：设定值不整形。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="320"/>
        <source>pi: the PI model of the session&apos;s last up-down sweep runs on the device as feedforward (PID + PI inverse); the model should then be identified through it (a step test with inverse pi).</source>
        <translation>PI：会话中最后一次先升后降扫描的 PI 模型在设备上作为前馈运行（PID + PI 逆模型）；此时模型应经由它辨识（逆模型为 PI 的阶跃测试）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="390"/>
        <source>Margin</source>
        <translation>裕量</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="391"/>
        <source>A structure with more parameters is recommended only if its fit is this many points better.</source>
        <translation>参数更多的结构只有在拟合度高出这么多个百分点时才被推荐。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="393"/>
        <source>Identification run</source>
        <translation>辨识运行</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_specs.cpp" line="394"/>
        <source>Initialization, then a step test, then TABLE I and the recommended model (paper, section III).</source>
        <translation>先初始化，再做阶跃测试，然后得到表 I 和推荐模型（论文第 III 节）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="97"/>
        <source>%1: a reference path needs both %2 and %3 (as piezoctl tune --method 2dof writes them)</source>
        <translation>%1：参考路径需要同时给出 %2 和 %3（即 piezoctl tune --method 2dof 输出的两项）</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="104"/>
        <location filename="../core/experiment/parameter_reader.cpp" line="109"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="118"/>
        <source>model: %1</source>
        <translation>模型：%1</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="126"/>
        <source>G(s) = %1</source>
        <translation>G(s) = %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="36"/>
        <source>sweep run %1 ran one way; a hysteresis model needs direction updown</source>
        <translation>扫描运行 %1 只朝一个方向；迟滞模型需要“先升后降”方向的扫描</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="39"/>
        <source>sweep run %1 has more than 2000 levels and stored no points</source>
        <translation>扫描运行 %1 超过 2000 级，未保存数据点</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="49"/>
        <source>sweep run %1 has %2 levels (both branches); a %3-operator hysteresis model needs at least %4: run the sweep again with a smaller increment, for example %5 V over %6..%7 V</source>
        <translation>扫描运行 %1 有 %2 个电平（两个分支）；%3 个算子的迟滞模型至少需要 %4 个：请以更小的增量重新扫描，例如在 %6..%7 V 上取 %5 V</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="72"/>
        <source>sweep run %1: hysteresis fit: %2</source>
        <translation>扫描运行 %1：迟滞拟合：%2</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="97"/>
        <source>sweep-run: there is no run %1 in the session</source>
        <translation>sweep-run: 会话中没有运行 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="102"/>
        <source>sweep-run: run %1 is not a completed sweep with a fit</source>
        <translation>sweep-run: 运行 %1 不是带拟合结果的已完成扫描</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="141"/>
        <source>inverse: pi: %1 fitted no rising line; a design through the inverse needs its slope</source>
        <translation>inverse: pi：%1 未拟合出上升直线；经逆模型的设计需要其斜率</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="168"/>
        <source>there is no run %1 in the session</source>
        <translation>会话中没有运行 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="174"/>
        <source>run %1 is a %2 run (%3), not a completed step test or identification run</source>
        <translation>运行 %1 是 %2 运行（%3），不是已完成的阶跃测试或辨识运行</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="188"/>
        <source>run %1 has %2 samples on channel %3; a step test needs at least 10</source>
        <translation>运行 %1 在通道 %3 上有 %2 个样本；阶跃测试至少需要 10 个</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="202"/>
        <source>run %1, sample %2 (t = %3 s): no %4; identification works in DAC codes and sensor counts</source>
        <translation>运行 %1，样本 %2（t = %3 s）：缺少%4；辨识使用 DAC 码和传感器计数</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="207"/>
        <source>DAC code</source>
        <translation>DAC 码</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="207"/>
        <source>sensor counts</source>
        <translation>传感器计数</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="229"/>
        <source>run %1, sample %2: time %3 s is not after the previous sample&apos;s</source>
        <translation>运行 %1，样本 %2：时间 %3 s 不晚于前一个样本</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="238"/>
        <source>run %1, sample %2: step %3 s differs from the sample time %4 s by more than 1% (uneven sampling)</source>
        <translation>运行 %1，样本 %2：步长 %3 s 与采样时间 %4 s 相差超过 1%（采样不均匀）</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="247"/>
        <source>%1 run %2, channel %3</source>
        <translation>%1 运行 %2，通道 %3</translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="75"/>
        <source>unknown experiment &apos;%1&apos; (%2)</source>
        <translation>未知实验“%1”（%2）</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="46"/>
        <source>zero %1 nm, std %2 nm</source>
        <translation>零位 %1 nm，标准差 %2 nm</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="50"/>
        <source>%1; NOT AT REST: drifting %2 nm/s (%3 nm over %4 s)</source>
        <translation>%1；未静止：漂移 %2 nm/s（%4 秒内 %3 nm）</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="54"/>
        <source>%1: at rest %2 s after the readings began; initialize again after that wait</source>
        <translation>%1：读数开始 %2 秒后静止；等待这么久后重新初始化</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="57"/>
        <source>%1: still %2 nm/s at the end of the watch; wait longer and initialize again</source>
        <translation>%1：观察结束时仍为 %2 nm/s；请等待更久后重新初始化</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="59"/>
        <source>%1: initialize again when the stack has settled</source>
        <translation>%1：堆叠稳定后重新初始化</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="76"/>
        <source>slope %1, hysteresis %2%</source>
        <translation>斜率 %1，迟滞 %2%</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="110"/>
        <source>inverse: pi: %1 fitted a degree-%2 polynomial; the step needs its line</source>
        <translation>inverse: pi：%1 拟合的是 %2 次多项式；阶跃需要其直线</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="127"/>
        <source>imported, %1 samples</source>
        <translation>已导入，%1 个采样</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="128"/>
        <source>gain %1 counts/code, settling %2 s</source>
        <translation>增益 %1 计数/码，调节时间 %2 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="181"/>
        <source>worst error %1% of range</source>
        <translation>最大误差 %1% 量程</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="204"/>
        <source>Inverse: the fit of sweep run %1.</source>
        <translation>逆映射：扫描运行 %1 的拟合。</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="212"/>
        <source>Inverse: the Prandtl-Ishlinskii model of %1, run on the device as its exact inverse; targets become positions.</source>
        <translation>逆模型：%1 的普朗特-伊什林斯基迟滞模型，由设备作为精确逆模型运行；目标成为位置。</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="215"/>
        <source>Inverse: the PI model needs an up-down sweep of this channel.</source>
        <translation>逆模型：PI 模型需要本通道的上下扫描。</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="217"/>
        <source>Inverse: the line of slope and intercept given here.</source>
        <translation>逆映射：使用此处给定斜率和截距的直线。</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="219"/>
        <source>Inverse: the fit of %1, the session&apos;s last sweep of this channel.</source>
        <translation>逆映射：%1 的拟合，即会话中该通道最后一次扫描。</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="225"/>
        <source>Inverse: eq. (2) (no completed sweep of this channel in the session).</source>
        <translation>逆映射：式 (2)（会话中该通道没有已完成的扫描）。</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="257"/>
        <source>not settled within the run</source>
        <translation>运行期间未稳定</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="259"/>
        <source>settling %1 s (predicted %2 s)</source>
        <translation>调节时间 %1 s（预测 %2 s）</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="265"/>
        <source>tracking RMS %1%</source>
        <translation>跟踪均方根误差 %1%</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="324"/>
        <source>no stable model</source>
        <translation>无稳定模型</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="325"/>
        <source>recommends %1p%2z%3, fit %4%, R² %5%</source>
        <translation>推荐 %1p%2z%3，拟合度 %4%，R² %5%</translation>
    </message>
    <message>
        <location filename="../core/experiment/kinds.cpp" line="393"/>
        <source>partial: %1 samples</source>
        <translation>部分：%1 个样本</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="260"/>
        <source>inverse: pi takes its model from a sweep; slope and intercept are for poly</source>
        <translation>inverse: pi 的模型取自扫描；斜率和截距只用于 poly</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="115"/>
        <source>inverse: pi needs an up-down sweep of channel %1 in the session (run sweep with direction updown)</source>
        <translation>inverse: pi 需要会话中通道 %1 的先升后降扫描（以“先升后降”方向运行扫描）</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="122"/>
        <source>inverse: pi: %1</source>
        <translation>inverse: pi：%1</translation>
    </message>
    <message>
        <location filename="../core/experiment/stored_runs.cpp" line="125"/>
        <source>%1, PI model (%2 operators, fit %3 counts RMS)</source>
        <translation>%1，PI 模型（%2 个算子，拟合 %3 计数 RMS）</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::ClosedLoopExperiment</name>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="193"/>
        <source>the reference spans %1..%2 nm, beyond the stroke 0..%3 nm (0..150 V at %4 counts per code, %5 nm per count)</source>
        <translation>参考信号范围为 %1..%2 nm，超出行程 0..%3 nm（0..150 V，每码 %4 个计数，每计数 %5 nm）</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="205"/>
        <source>from must be 0..150 V, not %1</source>
        <translation>from 必须为 0..150 V，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="207"/>
        <source>settle must be 0..1e4 s, not %1</source>
        <translation>settle 必须为 0..1e4 s，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="214"/>
        <source>PID gains refused: %1</source>
        <translation>PID 增益被拒绝：%1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="216"/>
        <source>b and c (the setpoint weights) must lie in 0..1, not %1 and %2</source>
        <translation>b 和 c（设定值权重）必须在 0..1 之间，而不是 %1 和 %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="220"/>
        <source>reference must be step, triangle or sine, not &apos;%1&apos;</source>
        <translation>reference 必须为阶跃、三角波或正弦（step、triangle、sine），而不是“%1”</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="227"/>
        <source>duration must be 10 samples to 1e5 s, not %1</source>
        <translation>duration 必须在 10 个采样周期到 1e5 s 之间，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="229"/>
        <source>setpoint must be a number of nm</source>
        <translation>setpoint 必须是以 nm 为单位的数值</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="235"/>
        <source>amplitude must be &gt; 0 nm, not %1</source>
        <translation>amplitude 必须 &gt; 0 nm，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="237"/>
        <source>period must be 10 samples to 1e5 s, not %1</source>
        <translation>period 必须在 10 个采样周期到 1e5 s 之间，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="239"/>
        <source>cycles must be 1..1000, not %1</source>
        <translation>cycles 必须为 1..1000，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="241"/>
        <source>offset must be a number of nm</source>
        <translation>offset 必须是以 nm 为单位的数值</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="244"/>
        <source>the prediction model (%1) is not a stable transfer function</source>
        <translation>预测模型（%1）不是稳定的传递函数</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="247"/>
        <source>the prediction model&apos;s DC gain must be &gt; 0 counts per code, not %1</source>
        <translation>预测模型的直流增益必须 &gt; 0 计数/码，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="250"/>
        <source>the nominal calibration must be &gt; 0 nm per count</source>
        <translation>标称标定值必须 &gt; 0 nm/计数</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="265"/>
        <source>%1: a feedforward filter or impulses need a setpoint filter (the reference path of piezoctl tune --method 2dof has all three)</source>
        <translation>%1：前馈滤波器或脉冲需要设定值滤波器（piezoctl tune --method 2dof 的参考路径三者俱全）</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="271"/>
        <source>%1: the reference path runs with the step reference, not %2</source>
        <translation>%1：参考路径只用于阶跃参考，不能用于 %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="286"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="299"/>
        <source>sending the hysteresis model</source>
        <translation>发送迟滞模型</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="310"/>
        <source>moving to %1 V</source>
        <translation>移动到 %1 V</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="320"/>
        <source>reading the sequence&apos;s state</source>
        <translation>读取序列状态</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="323"/>
        <source>at rest at %1 V: %2 %</source>
        <translation>在 %1 V 静止：%2 %</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="327"/>
        <source>the move to %1 V was aborted on the device</source>
        <translation>移动到 %1 V 在设备上被中止</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="340"/>
        <source>reading the channel&apos;s position and calibration</source>
        <translation>正在读取通道的位置和标定</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="369"/>
        <source>starting the reference</source>
        <translation>正在启动参考信号</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="392"/>
        <source>switching the hysteresis inverse off</source>
        <translation>关闭迟滞逆模型</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="397"/>
        <source>setting the inverse&apos;s feedforward form</source>
        <translation>设置逆模型的前馈形式</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="399"/>
        <source>switching the hysteresis inverse on</source>
        <translation>开启迟滞逆模型</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="407"/>
        <source>switching the reference path off</source>
        <translation>关闭参考路径</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="409"/>
        <source>sending the reference path</source>
        <translation>发送参考路径</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="412"/>
        <source>switching the reference path on</source>
        <translation>开启参考路径</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="415"/>
        <source>setting the PID gains</source>
        <translation>正在设置 PID 增益</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="380"/>
        <source>configuring the recorder</source>
        <translation>正在配置记录器</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="222"/>
        <source>sample must be 0.001..10 s, not %1</source>
        <translation>sample 周期必须为 0.001..10 s，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="225"/>
        <source>pre-step must be 0..1e4 s, not %1</source>
        <translation>pre-step 时间必须为 0..1e4 s，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="231"/>
        <source>step-size must be a non-zero number of nm, not %1</source>
        <translation>step-size 阶跃必须是非零的 nm 数值，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="384"/>
        <source>closing the loop</source>
        <translation>正在闭合回路</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="425"/>
        <source>switching the reference path off failed: %1</source>
        <translation>关闭参考路径失败：%1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="431"/>
        <source>switching the hysteresis inverse off failed: %1</source>
        <translation>关闭迟滞逆模型失败：%1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="443"/>
        <source>the device opened the loop at t = %1 s (emergency stop or watchdog)</source>
        <translation>设备在 t = %1 s 时断开了回路（急停或看门狗）</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="451"/>
        <source>closed loop: %1 s of %2 s</source>
        <translation>闭环：%1 s / %2 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="467"/>
        <source>only %1 records arrived</source>
        <translation>仅收到 %1 条记录</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="529"/>
        <source>the prediction failed: %1</source>
        <translation>预测失败：%1</translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="633"/>
        <source>the PID trial is not stored: %1</source>
        <translation>PID 试验未保存：%1</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::Experiment</name>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="36"/>
        <source>lost the link to %1 during the run (the device ramps its outputs to 0 V)</source>
        <translation>运行期间与 %1 的链路中断（设备将其输出斜坡降至 0 V）</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="56"/>
        <source>channel must be 1..%1, not %2</source>
        <translation>通道必须为 1..%1，而不是 %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="77"/>
        <source>not connected to a device</source>
        <translation>未连接到设备</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="91"/>
        <source>the run is not stored: %1</source>
        <translation>运行未保存：%1</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="116"/>
        <source>taking control of the device</source>
        <translation>正在获取设备控制权</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="118"/>
        <source>bringing channel %1 to 0 V</source>
        <translation>正在将通道 %1 置为 0 V</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="119"/>
        <source>reading the servo rate</source>
        <translation>正在读取伺服频率</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="132"/>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="142"/>
        <source>%1 failed: %2</source>
        <translation>%1 失败：%2</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="153"/>
        <source>recorder: %1</source>
        <translation>记录器：%1</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="155"/>
        <source>the device lost %1 records (the host read too slowly)</source>
        <translation>设备丢失了 %1 条记录（主机读取过慢）</translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="228"/>
        <source>making channel %1 safe failed: %2</source>
        <translation>使通道 %1 进入安全状态失败：%2</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="24"/>
        <source>the hysteresis model cannot run on the device: %1</source>
        <translation>该迟滞模型无法在设备上运行：%1</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::IdentifyExperiment</name>
    <message>
        <location filename="../core/experiment/identify.cpp" line="69"/>
        <source>identification: fitting %1 structures</source>
        <translation>辨识：正在拟合 %1 个结构</translation>
    </message>
    <message>
        <location filename="../core/experiment/identify.cpp" line="92"/>
        <source>identification: %1</source>
        <translation>辨识：%1</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::InitExperiment</name>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="30"/>
        <source>samples must be 2..100000, not %1</source>
        <translation>samples 必须为 2..100000，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="32"/>
        <source>period must be 0.001..60 s, not %1</source>
        <translation>period 必须为 0.001..60 s，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="34"/>
        <source>drift-warn must be &gt;= 0 nm, not %1</source>
        <translation>drift-warn 漂移警告阈值必须 &gt;= 0 nm，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="36"/>
        <source>rest-watch must be 0..3600 s, not %1</source>
        <translation>rest-watch 等待静止时间须为 0..3600 秒，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="48"/>
        <source>configuring the recorder</source>
        <translation>正在配置记录器</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="49"/>
        <source>reading the device time</source>
        <translation>正在读取设备时间</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="89"/>
        <source>initialization: %1/%2 samples</source>
        <translation>初始化：%1/%2 个样本</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="102"/>
        <source>initialization: not at rest; watching the drift (%1 s of %2 s)</source>
        <translation>初始化：未静止；正在观察漂移（%1 秒 / %2 秒）</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="114"/>
        <source>the stack came to rest %1 s after the readings began (zero then %2 nm): wait that long after a move before initializing</source>
        <translation>堆叠在读数开始 %1 秒后静止（此时零点 %2 nm）：移动后请等待这么久再初始化</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="122"/>
        <source>still drifting %1 nm/s %2 s after the readings began: wait longer than that before initializing</source>
        <translation>读数开始 %2 秒后仍以 %1 nm/s 漂移：初始化前请等待更久</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="134"/>
        <source>drift of %1 nm over %2 s exceeds %3 nm: the stack was not at rest</source>
        <translation>%2 s 内漂移 %1 nm，超过 %3 nm：驱动器未处于静止状态</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::Reader</name>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="23"/>
        <source>&apos;%1&apos; is not a parameter of %2 (%3)</source>
        <translation>“%1”不是 %2 的参数（%3）</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="45"/>
        <source>%1 must be a number, not &apos;%2&apos;</source>
        <translation>%1 必须是数字，而不是“%2”</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="66"/>
        <source>%1 must be a whole number, not &apos;%2&apos;</source>
        <translation>%1 必须是整数，而不是“%2”</translation>
    </message>
    <message>
        <location filename="../core/experiment/parameter_reader.cpp" line="79"/>
        <source>%1: &apos;%2&apos; is not a number</source>
        <translation>%1：“%2”不是数字</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::StepExperiment</name>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="178"/>
        <source>%1 must be 0..150 V, not %2</source>
        <translation>%1 必须为 0..150 V，而不是 %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="180"/>
        <source>the step from %1 V to %2 V is smaller than one DAC code (2.29 mV)</source>
        <translation>从 %1 V 到 %2 V 的阶跃小于一个 DAC 码（2.29 mV）</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="187"/>
        <source>max-duration must be more than the pre-step time (%1 s) and at most 1e5 s, not %2</source>
        <translation>max-duration 必须大于阶跃前时长（%1 s）且不超过 1e5 s，而不是 %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="183"/>
        <source>sample must be 0.001..10 s, not %1</source>
        <translation>sample 周期必须为 0.001..10 s，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="185"/>
        <source>pre-step must be 0..1000 s, not %1</source>
        <translation>pre-step 时间必须为 0..1000 s，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="192"/>
        <source>window (the settling window) must be at least one sample</source>
        <translation>window 稳定判定窗口至少要有一个采样</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="194"/>
        <source>hold (the settling hold) must be &gt;= 0 s</source>
        <translation>hold 稳定保持时间必须 &gt;= 0 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="196"/>
        <source>band (the settling band) must be in (0, 1)</source>
        <translation>band 稳定误差带必须在 (0, 1) 之间</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="201"/>
        <source>the sweep&apos;s line must rise (slope &gt; 0 counts per code)</source>
        <translation>扫描直线必须上升（斜率 &gt; 0 计数/码）</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="203"/>
        <source>settle must be 0..1e4 s, not %1</source>
        <translation>settle 必须为 0..1e4 s，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="218"/>
        <source>sending the hysteresis model</source>
        <translation>发送迟滞模型</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="221"/>
        <source>switching the hysteresis inverse on</source>
        <translation>开启迟滞逆模型</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="225"/>
        <source>reading the calibration</source>
        <translation>读取标定</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="230"/>
        <source>positioning at %1 nm</source>
        <translation>定位到 %1 nm</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="251"/>
        <source>switching the hysteresis inverse off failed: %1</source>
        <translation>关闭迟滞逆模型失败：%1</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="261"/>
        <source>configuring the recorder</source>
        <translation>正在配置记录器</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="267"/>
        <source>starting the step sequence</source>
        <translation>正在启动阶跃序列</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="293"/>
        <source>step test: %1 s of at most %2 s</source>
        <translation>阶跃测试：%1 s / 最长 %2 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="298"/>
        <source>no steady state within %1 s; the record ends there</source>
        <translation>%1 s 内未达到稳态；记录在此结束</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::SweepExperiment</name>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="54"/>
        <source>from must be 0..150 V, not %1</source>
        <translation>from 必须为 0..150 V，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="56"/>
        <source>to must be 0..150 V, not %1</source>
        <translation>to 必须为 0..150 V，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="58"/>
        <source>to (%1 V) must be above from (%2 V)</source>
        <translation>to (%1 V) 必须高于 from (%2 V)</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="62"/>
        <source>increment must be at least one DAC code (0.0023 V), not %1</source>
        <translation>increment 至少为一个 DAC 码（0.0023 V），而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="65"/>
        <source>increment (%1 V) must not exceed the range (%2 V)</source>
        <translation>increment (%1 V) 不得超过量程 (%2 V)</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="68"/>
        <source>dwell must be more than 0 and at most 1e4 s, not %1</source>
        <translation>dwell 必须大于 0 且不超过 1e4 s，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="70"/>
        <source>averaging fraction must be in (0, 1], not %1</source>
        <translation>平均比例必须在 (0, 1] 之间，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="74"/>
        <source>direction must be up, down or updown, not &apos;%1&apos;</source>
        <translation>direction 必须为上升、下降或先升后降（up、down、updown），而不是“%1”</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="76"/>
        <source>fit degree must be 1..5, not %1</source>
        <translation>拟合阶次必须为 1..5，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="95"/>
        <source>configuring the recorder</source>
        <translation>正在配置记录器</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="98"/>
        <source>starting the staircase</source>
        <translation>正在启动阶梯信号</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="114"/>
        <source>reading the staircase&apos;s state</source>
        <translation>正在读取阶梯信号的状态</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="117"/>
        <source>sweep: %1 levels of %2</source>
        <translation>扫描：%1 / %2 个电平</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="119"/>
        <source>the staircase was aborted on the device</source>
        <translation>阶梯信号在设备上被中止</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="177"/>
        <source>only %1 levels were recorded, too few for the fit</source>
        <translation>仅记录了 %1 个电平，不足以拟合</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="186"/>
        <source>steady-state fit: %1</source>
        <translation>稳态拟合：%1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="212"/>
        <source>%1 levels recorded of %2 expected</source>
        <translation>已记录 %1 个电平，预期 %2 个</translation>
    </message>
</context>
<context>
    <name>piezo::experiment::VerifyExperiment</name>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="245"/>
        <source>settle must be 0..1e4 s</source>
        <translation>settle 必须为 0..1e4 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="247"/>
        <source>average must be in (0, 1e4] s</source>
        <translation>average 必须在 (0, 1e4] s 之间</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="249"/>
        <source>the output range must be &gt; 0 counts</source>
        <translation>输出范围必须 &gt; 0 计数</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="266"/>
        <source>the static map cannot be inverted: %1</source>
        <translation>静态映射无法求逆：%1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="243"/>
        <source>targets: at least one is needed</source>
        <translation>targets：至少需要一个目标值</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="251"/>
        <source>approach-hold must be 0..1e4 s</source>
        <translation>approach-hold 趋近保持时间必须为 0..1e4 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="257"/>
        <source>targets: %1 is not a number</source>
        <translation>targets：目标 %1 不是数字</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="261"/>
        <source>slope must be &gt; 0 counts per code</source>
        <translation>slope 静态斜率必须 &gt; 0 计数/码</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="263"/>
        <source>intercept must be finite</source>
        <translation>intercept 静态截距必须为有限值</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="269"/>
        <source>targets: %1 counts is outside the reachable range %2..%3 counts</source>
        <translation>targets：目标 %1 计数超出可达范围 %2..%3 计数</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="297"/>
        <source>sending the hysteresis model</source>
        <translation>发送迟滞模型</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="299"/>
        <source>switching the hysteresis inverse on</source>
        <translation>开启迟滞逆模型</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="301"/>
        <source>reading the calibration</source>
        <translation>读取标定</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="314"/>
        <source>configuring the recorder</source>
        <translation>正在配置记录器</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="316"/>
        <source>reading the device time</source>
        <translation>正在读取设备时间</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="338"/>
        <source>approaching from %1 V</source>
        <translation>从 %1 V 趋近</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="351"/>
        <source>positioning at %1 nm</source>
        <translation>定位到 %1 nm</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="356"/>
        <source>applying DAC code %1</source>
        <translation>正在施加 DAC 码 %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="391"/>
        <source>verification: target %1 of %2</source>
        <translation>验证：目标 %1 / %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="442"/>
        <source>switching the hysteresis inverse off</source>
        <translation>关闭迟滞逆模型</translation>
    </message>
</context>
<context>
    <name>piezo::ident::ModelTable</name>
    <message>
        <location filename="../core/ident/model_table.cpp" line="181"/>
        <source>%1 models whose estimated initial state leaves the record (it cancels the level) were not considered.</source>
        <translation>%1 个模型的估计初始状态超出记录范围（抵消了输出电平），未予考虑。</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="185"/>
        <source>1 model whose estimated initial state leaves the record (it cancels the level) was not considered.</source>
        <translation>1 个模型的估计初始状态超出记录范围（抵消了输出电平），未予考虑。</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="197"/>
        <source>No identified model is stable, so none is recommended.</source>
        <translation>没有稳定的辨识模型，因此不作推荐。</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="199"/>
        <source>No stable model has its initial state inside the record, so none is recommended.</source>
        <translation>没有稳定模型的初始状态位于记录范围内，因此不推荐任何模型。</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="234"/>
        <source>%1 has the best fit on the validation data (%2%) and no simpler stable model comes within %3 points of it.</source>
        <translation>%1 在验证数据上拟合最好（%2%），且没有更简单的稳定模型与其相差在 %3 个百分点以内。</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="236"/>
        <source>%1 has the best fit (%2%) and no simpler stable model comes within %3 points of it.</source>
        <translation>%1 拟合最好（%2%），且没有更简单的稳定模型与其相差在 %3 个百分点以内。</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="241"/>
        <source>%1 fits the validation data %2%, within %3 points of the best, %4 (%5%), with %6 parameters instead of %7.</source>
        <translation>%1 在验证数据上拟合 %2%，与最优者 %4（%5%）相差在 %3 个百分点以内，参数为 %6 个而非 %7 个。</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="243"/>
        <source>%1 fits %2%, within %3 points of the best, %4 (%5%), with %6 parameters instead of %7.</source>
        <translation>%1 拟合 %2%，与最优者 %4（%5%）相差在 %3 个百分点以内，参数为 %6 个而非 %7 个。</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="250"/>
        <source>It is non-minimum-phase (a right-half-plane zero): expect an initial undershoot and keep the loop gain moderate.</source>
        <translation>它是非最小相位的（右半平面零点）：预计会有初始下冲，回路增益应保持适中。</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="257"/>
        <source>%1 unstable models were not considered.</source>
        <translation>%1 个不稳定模型未予考虑。</translation>
    </message>
    <message>
        <location filename="../core/ident/model_table.cpp" line="259"/>
        <source>%1 unstable model was not considered.</source>
        <translation>%1 个不稳定模型未予考虑。</translation>
    </message>
</context>
<context>
    <name>piezo::link</name>
    <message>
        <location filename="../core/link/link_budget.cpp" line="26"/>
        <source>serial %1 baud 8N1 (%2 bytes/s)</source>
        <translation>串口 %1 波特 8N1（%2 字节/s）</translation>
    </message>
    <message>
        <location filename="../core/link/link_budget.cpp" line="39"/>
        <source>%1 records/s per channel: the link is not rate-limited</source>
        <translation>每通道 %1 条记录/s：链路不受速率限制</translation>
    </message>
    <message>
        <location filename="../core/link/link_budget.cpp" line="77"/>
        <source>the requested %1 records/s per channel fit</source>
        <translation>所请求的每通道 %1 条记录/s 可以满足</translation>
    </message>
    <message>
        <location filename="../core/link/link_budget.cpp" line="80"/>
        <source>%1 channel(s) at %2 records/s would need %3 bytes/s, %4% of the line</source>
        <translation>%1 个通道以 %2 条记录/s 需要 %3 字节/s，占线路的 %4%</translation>
    </message>
    <message>
        <location filename="../core/link/link_budget.cpp" line="85"/>
        <source>%1: %2 records/s per channel (one every %3 ticks) on %4 of %5 channel(s), %6 bytes/s = %7% of the line (budget %8%), pulls of at most %9 records every %10 ms; %11</source>
        <translation>%1：%4/%5 个通道上每通道 %2 条记录/s（每 %3 个节拍一条），%6 字节/s = 线路的 %7%（预算 %8%），每 %10 ms 最多读取 %9 条记录；%11</translation>
    </message>
    <message>
        <location filename="../core/link/link_budget.cpp" line="88"/>
        <source>rate-limited link</source>
        <translation>速率受限的链路</translation>
    </message>
</context>
<context>
    <name>piezo::link::IoDeviceLink</name>
    <message>
        <location filename="../core/link/io_device_link.cpp" line="18"/>
        <source>closed</source>
        <translation>闭环</translation>
    </message>
</context>
<context>
    <name>piezo::link::SerialLink</name>
    <message>
        <location filename="../core/link/serial_link.cpp" line="36"/>
        <source>cannot open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
</context>
<context>
    <name>piezo::link::SimLink</name>
    <message>
        <location filename="../core/link/sim_link.cpp" line="40"/>
        <source>embedded controller: %1</source>
        <translation>内置控制器：%1</translation>
    </message>
    <message>
        <location filename="../core/link/sim_link.cpp" line="70"/>
        <source>closed</source>
        <translation>已关闭</translation>
    </message>
</context>
<context>
    <name>piezo::link::TcpLink</name>
    <message>
        <location filename="../core/link/tcp_link.cpp" line="14"/>
        <source>no answer from %1 within %2 ms</source>
        <translation>%2 ms 内 %1 无应答</translation>
    </message>
    <message>
        <location filename="../core/link/tcp_link.cpp" line="34"/>
        <source>the controller closed the connection</source>
        <translation>控制器关闭了连接</translation>
    </message>
</context>
<context>
    <name>piezo::session</name>
    <message>
        <location filename="../core/session/servo_design.cpp" line="97"/>
        <source>Trial</source>
        <translation>试验</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="97"/>
        <source>Kind</source>
        <translation>类型</translation>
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
        <translation>调节时间（预测）</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="98"/>
        <source>Settling meas.</source>
        <translation>调节时间（实测）</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="104"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="108"/>
        <source>step run %1</source>
        <translation>阶跃运行 %1</translation>
    </message>
    <message>
        <location filename="../core/session/servo_design.cpp" line="108"/>
        <source>applied</source>
        <translation>已应用</translation>
    </message>
</context>
<context>
    <name>piezo::session::AppSession</name>
    <message>
        <location filename="../core/session/app_session.cpp" line="30"/>
        <source>coarse axis %1 (%2)</source>
        <translation>粗调轴 %1（%2）</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="76"/>
        <source>connecting to %1</source>
        <translation>正在连接到 %1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="103"/>
        <source>%1: the link was lost during the run of %2 steps (the controller&apos;s watchdog stops it)</source>
        <translation>%1：%2 步的运行期间链路中断（控制器的看门狗会将其停止）</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="111"/>
        <source>link to %1 lost: reconnecting (the device&apos;s watchdog ramps its outputs to 0 V)</source>
        <translation>到 %1 的链路中断：正在重新连接（设备的看门狗将其输出斜坡降至 0 V）</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="115"/>
        <source>disconnected</source>
        <translation>已断开</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="117"/>
        <source>connected: %1</source>
        <translation>已连接：%1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="124"/>
        <source>at connection</source>
        <translation>连接时</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="140"/>
        <source>read-only: another host holds control of the controller</source>
        <translation>只读：另一台主机持有控制器的控制权</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="152"/>
        <source>not connected: %1 V not sent</source>
        <translation>未连接：%1 V 未发送</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="154"/>
        <location filename="../core/session/app_session.cpp" line="845"/>
        <location filename="../core/session/app_session.cpp" line="867"/>
        <source>channel %1 is running an experiment: cancel it first</source>
        <translation>通道 %1 正在运行实验：请先取消</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="159"/>
        <source>channel %1 set to %2 V</source>
        <translation>通道 %1 设为 %2 V</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="161"/>
        <source>channel %1: %2 V refused: %3</source>
        <translation>通道 %1：%2 V 被拒绝：%3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="172"/>
        <source>EMERGENCY STOP: every output ramped to 0 V</source>
        <translation>急停：所有输出已斜坡降至 0 V</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="173"/>
        <source>emergency stop failed: %1</source>
        <translation>急停失败：%1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="252"/>
        <source>channel %1: the recorder lost %2 records (a gap in the trace)</source>
        <translation>通道 %1：记录器丢失了 %2 条记录（曲线中出现间隙）</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="288"/>
        <source>channel %1: the controller restarted (its clock went back from %2 s to %3 s); the trace starts again</source>
        <translation>通道 %1：控制器已重启（其时钟从 %2 s 回到 %3 s）；曲线重新开始</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="300"/>
        <source>after the restart</source>
        <translation>重启后</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="356"/>
        <source>no session is open: the model cannot be kept</source>
        <translation>未打开会话：无法保存模型</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="376"/>
        <source>channel %1 controls with %2 (%3): %4</source>
        <translation>通道 %1 使用 %2（%3）进行控制：%4</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="470"/>
        <source>not connected: the gains were not sent</source>
        <translation>未连接：增益未发送</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="473"/>
        <source>channel %1: reference path refused: %2</source>
        <translation>通道 %1：参考路径被拒绝：%2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="483"/>
        <source>channel %1 runs Kp %2, Ki %3, Kd %4, N %5, b %6, c %7</source>
        <translation>通道 %1 运行 Kp %2、Ki %3、Kd %4、N %5、b %6、c %7</translation>
    </message>
    <message numerus="yes">
        <location filename="../core/session/app_session.cpp" line="492"/>
        <source>; reference path: %n impulse(s) over %1 s</source>
        <translation>
            <numerusform>；参考路径：%n 个脉冲，历时 %1 s</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="443"/>
        <source>PID gains</source>
        <translation>PID 参数</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="266"/>
        <source>%1 records/s of channels %2, as asked</source>
        <translation>通道 %2 每秒 %1 条记录，按要求</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="414"/>
        <source>switching the PI inverse on</source>
        <translation>打开 PI 逆模型</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="415"/>
        <source>switching the PI inverse off</source>
        <translation>关闭 PI 逆模型</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="432"/>
        <source>the inverse&apos;s cascade form</source>
        <translation>逆模型的级联形式</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="433"/>
        <source>the inverse&apos;s feedforward form</source>
        <translation>逆模型的前馈形式</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="448"/>
        <source>switching the reference path off</source>
        <translation>关闭参考路径</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="456"/>
        <source>reference path</source>
        <translation>参考路径</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="460"/>
        <source>switching the reference path on</source>
        <translation>开启参考路径</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="495"/>
        <source>; through the PI inverse</source>
        <translation>；经 PI 逆模型</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="526"/>
        <source>channel %1: %2 failed: %3</source>
        <translation>通道 %1：%2 失败：%3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="537"/>
        <source>%1; the previous design was restored</source>
        <translation>%1；已恢复之前的设计</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="538"/>
        <source>%1; restoring the previous design failed too (%2: %3)</source>
        <translation>%1；恢复之前的设计也失败了（%2：%3）</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="552"/>
        <source>channel %1: the design it runs could not be read (%2): nothing was sent</source>
        <translation>通道 %1：无法读取其正在运行的设计（%2）：未发送任何内容</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="573"/>
        <source>reading the design back</source>
        <translation>回读设计</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="575"/>
        <source>the gains&apos; read-back</source>
        <translation>增益的回读</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="576"/>
        <source>the device runs other gains than were sent</source>
        <translation>设备运行的增益与发送的不同</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="578"/>
        <source>the reference path&apos;s read-back</source>
        <translation>参考路径的回读</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="580"/>
        <source>the device still runs a reference path</source>
        <translation>设备仍在运行参考路径</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="581"/>
        <source>the device runs another reference path than was sent</source>
        <translation>设备运行的参考路径与发送的不同</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="584"/>
        <location filename="../core/session/app_session.cpp" line="588"/>
        <source>the PI inverse&apos;s read-back</source>
        <translation>PI 逆模型的回读</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="585"/>
        <source>the inverse is not on</source>
        <translation>逆模型未打开</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="586"/>
        <source>the inverse is not off</source>
        <translation>逆模型未关闭</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="589"/>
        <source>the inverse runs in the cascade form, not the feedforward form the design is for</source>
        <translation>逆模型以级联形式运行，而非该设计所针对的前馈形式</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="671"/>
        <source>run %1 was interrupted (the program or the machine stopped during it); its data up to then is kept</source>
        <translation>运行 %1 被中断（程序或计算机在运行期间停止）；已保留截至当时的数据</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="675"/>
        <source>session %1</source>
        <translation>会话 %1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="685"/>
        <source>an experiment is running: the session cannot change now</source>
        <translation>实验正在运行：现在无法切换会话</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="728"/>
        <source>not connected: the %1 was not started</source>
        <translation>未连接：%1未启动</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="730"/>
        <source>channel %1 is already running a %2</source>
        <translation>通道 %1 已在运行%2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="752"/>
        <source>%1 on channel %2 started</source>
        <translation>通道 %2 上的%1已启动</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="770"/>
        <source>%1 on channel %2 (run %3)</source>
        <translation>通道 %2 上的%1（运行 %3）</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="775"/>
        <source>%1 completed</source>
        <translation>%1 已完成</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="777"/>
        <source>%1 cancelled: the channel is at 0 V in open loop</source>
        <translation>%1 已取消：通道处于 0 V 开环状态</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="780"/>
        <source>%1 failed: %2</source>
        <translation>%1 失败：%2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="782"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="843"/>
        <source>not connected: the move of channel %1 to %2 nm was not sent</source>
        <translation>未连接：通道 %1 移动到 %2 nm 的指令未发送</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="852"/>
        <source>channel %1 (%2): moving to %3 nm</source>
        <translation>通道 %1（%2）：正在移动到 %3 nm</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="856"/>
        <source>channel %1: move to %2 nm refused: %3</source>
        <translation>通道 %1：移动到 %2 nm 被拒绝：%3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="864"/>
        <source>not connected: the move of manipulator %1 was not sent</source>
        <translation>未连接：操纵器 %1 的移动指令未发送</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="878"/>
        <source>manipulator %1: moving to %2 nm</source>
        <translation>操纵器 %1：正在移动到 %2 nm</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="880"/>
        <source>manipulator %1: move to %2 nm refused: %3</source>
        <translation>操纵器 %1：移动到 %2 nm 被拒绝：%3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="897"/>
        <source>channel %1: positioning settings refused: %2</source>
        <translation>通道 %1：定位设置被拒绝：%2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="906"/>
        <source>the controller saved its settings to register %1 (*SAV %1)</source>
        <translation>控制器已将其设置保存到寄存器 %1（*SAV %1）</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="907"/>
        <source>the controller did not save its settings: %1</source>
        <translation>控制器未保存其设置：%1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="912"/>
        <source>the controller recalled register %1 (*RCL %1)</source>
        <translation>控制器已调用寄存器 %1（*RCL %1）</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="915"/>
        <source>after the recall</source>
        <translation>调用后</translation>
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
        <translation>%1 以 %2 步进</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1060"/>
        <source>%1: %2 refused: %3</source>
        <translation>%1：%2 被拒绝：%3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="913"/>
        <source>the controller did not recall register %1: %2</source>
        <translation>控制器未调用寄存器 %1：%2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="945"/>
        <source>controller settings read back %1: no channel runs a design</source>
        <translation>%1读回控制器设置：没有通道运行控制器设计</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="947"/>
        <source>controller settings read back %1: designs on channels %2; PI models on channels %3</source>
        <translation>%1读回控制器设置：通道 %2 运行控制器设计；通道 %3 有 PI 模型</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="950"/>
        <location filename="../core/session/app_session.cpp" line="951"/>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="962"/>
        <source>not connected: the run of %1 steps on %2 was not sent</source>
        <translation>未连接：%2 上 %1 步的运行未发送</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="980"/>
        <source>%1: the run of %2 steps was refused: %3</source>
        <translation>%1：%2 步的运行被拒绝：%3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="992"/>
        <source>%1: the run of %2 steps was replaced after %3 steps by a new one</source>
        <translation>%1：%2 步的运行在 %3 步后被新的运行取代</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="996"/>
        <source>%1: the run of %2 steps was replaced by a new one</source>
        <translation>%1：%2 步的运行被新的运行取代</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1007"/>
        <source>%1: run of %2 steps started from count %3</source>
        <translation>%1：%2 步的运行已从计数 %3 开始</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1025"/>
        <source>%1: stop refused: %2</source>
        <translation>%1：停止被拒绝：%2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1028"/>
        <source>%1 stopped</source>
        <translation>%1 已停止</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1042"/>
        <source>%1: step count zeroed</source>
        <translation>%1：步数计数已清零</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1038"/>
        <source>%1: zeroing the count refused: %2</source>
        <translation>%1：计数清零被拒绝：%2</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1149"/>
        <source>%1: run of %2 steps done, count %3</source>
        <translation>%1：%2 步的运行已完成，计数 %3</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1154"/>
        <source>stopped by the operator</source>
        <translation>由操作员停止</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1157"/>
        <source>emergency stop</source>
        <translation>急停</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1160"/>
        <source>stopped by the controller: E-stop, watchdog, *RST or another host</source>
        <translation>由控制器停止：急停、看门狗、*RST 或其他主机</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1164"/>
        <source>%1: run of %2 steps stopped after %3 (%4), count %5</source>
        <translation>%1：%2 步的运行在 %3 步后停止（%4），计数 %5</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="1172"/>
        <source>%1: run of %2 steps stopped (%3), count %4</source>
        <translation>%1：%2 步的运行已停止（%3），计数 %4</translation>
    </message>
</context>
<context>
    <name>piezo::session::OnlineModel</name>
    <message>
        <location filename="../core/session/online_model.cpp" line="146"/>
        <source>channel %1: the excitation ended with the link (the device&apos;s watchdog ramps the outputs to 0 V)</source>
        <translation>通道 %1：激励随链路中断而结束（设备的看门狗将输出斜坡降至 0 V）</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="164"/>
        <source>The structure must have 1 to 6 poles, not %1.</source>
        <translation>结构必须有 1 到 6 个极点，而不是 %1 个。</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="166"/>
        <source>The structure&apos;s zeros (%1) must be at least 0 and fewer than its poles (%2).</source>
        <translation>结构的零点数（%1）必须不小于 0 且少于极点数（%2）。</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="170"/>
        <source>The window must be a positive number of seconds.</source>
        <translation>窗口必须为正的秒数。</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="174"/>
        <source>The window must hold at least %1 samples: %2 s at the live rate of %3 Hz holds %4.</source>
        <translation>窗口至少要包含 %1 个样本：在 %3 Hz 的实时速率下，%2 s 仅包含 %4 个。</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="182"/>
        <source>The window must fit in the channel&apos;s buffer: %1 s at %2 Hz is more than its %3 samples.</source>
        <translation>窗口必须能放入通道的缓冲区：%2 Hz 下 %1 s 超过其 %3 个样本。</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="188"/>
        <source>The period must be a positive number of seconds.</source>
        <translation>周期必须为正的秒数。</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="195"/>
        <source>online model: options refused: %1</source>
        <translation>在线模型：选项被拒绝：%1</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="218"/>
        <source>channel %1 does not exist (1 to %2)</source>
        <translation>通道 %1 不存在（1 到 %2）</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="336"/>
        <source>channel %1&apos;s buffer was reset (the controller restarted): the next fit waits for %2 s of new data</source>
        <translation>通道 %1 的缓冲区已复位（控制器已重启）：下一次拟合需等待 %2 s 的新数据</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="344"/>
        <source>the previous fit is still running: the window ending at %1 s was skipped (a longer period or a shorter window avoids this)</source>
        <translation>上一次拟合仍在进行：跳过了截止于 %1 s 的窗口（加长周期或缩短窗口可避免）</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="397"/>
        <source>the fit of the window failed: %1</source>
        <translation>窗口拟合失败：%1</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="436"/>
        <source>not connected: channel %1 was not excited</source>
        <translation>未连接：通道 %1 未被激励</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="438"/>
        <source>another host holds control of the controller: channel %1 was not excited</source>
        <translation>另一台主机持有控制器的控制权：通道 %1 未被激励</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="442"/>
        <source>channel %1 is running a %2: cancel it first</source>
        <translation>通道 %1 正在运行%2：请先取消</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="446"/>
        <source>channel %1 is in closed loop: open its loop (Position page) before exciting it for the online model</source>
        <translation>通道 %1 处于闭环：请先在“定位”页打开其回路，再为在线模型施加激励</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="453"/>
        <source>the excitation&apos;s levels must be within 0..150 V, not %1..%2 V</source>
        <translation>激励电平必须在 0..150 V 之内，而不是 %1..%2 V</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="457"/>
        <source>the excitation&apos;s low level (%1 V) must be below its high level (%2 V)</source>
        <translation>激励的低电平（%1 V）必须低于高电平（%2 V）</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="461"/>
        <source>the excitation&apos;s period must be a positive number of seconds</source>
        <translation>激励周期必须为正的秒数</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="463"/>
        <source>the excitation needs at least one cycle, not %1</source>
        <translation>激励至少需要一个周期，而不是 %1</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="476"/>
        <source>channel %1: online-model staircase %2..%3 V, %4 cycles of %5 s</source>
        <translation>通道 %1：在线模型阶梯激励 %2..%3 V，%4 个周期，每周期 %5 s</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="491"/>
        <source>channel %1: the sine excitation was refused: %2</source>
        <translation>通道 %1：正弦激励被拒绝：%2</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="493"/>
        <source>channel %1: online-model sine %2..%3 V, %4 cycles of %5 s</source>
        <translation>通道 %1：在线模型正弦激励 %2..%3 V，%4 个周期，每周期 %5 s</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="518"/>
        <source>channel %1: the staircase excitation was refused: %2</source>
        <translation>通道 %1：阶梯激励被拒绝：%2</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="542"/>
        <source>channel %1: the excitation is done</source>
        <translation>通道 %1：激励已完成</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="545"/>
        <source>channel %1: the excitation was aborted (%2)</source>
        <translation>通道 %1：激励被中止（%2）</translation>
    </message>
    <message>
        <location filename="../core/session/online_model.cpp" line="554"/>
        <source>channel %1: the excitation was stopped (the output holds its last value)</source>
        <translation>通道 %1：激励已停止（输出保持最后的值）</translation>
    </message>
</context>
<context>
    <name>piezo::session::Positioner</name>
    <message>
        <location filename="../core/session/positioner.cpp" line="61"/>
        <source>the link to the controller was lost</source>
        <translation>与控制器的连接已断开</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="67"/>
        <source>emergency stop: every output ramps to 0 V</source>
        <translation>急停：所有输出斜降至 0 V</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="96"/>
        <source>there is no channel %1</source>
        <translation>没有通道 %1</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="98"/>
        <location filename="../core/session/positioner.cpp" line="172"/>
        <source>not connected: channel %1 was not moved</source>
        <translation>未连接：通道 %1 未移动</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="100"/>
        <location filename="../core/session/positioner.cpp" line="174"/>
        <source>channel %1: the target is not a number</source>
        <translation>通道 %1：目标不是数字</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="102"/>
        <location filename="../core/session/positioner.cpp" line="176"/>
        <location filename="../core/session/positioner.cpp" line="262"/>
        <source>channel %1 is running an experiment: cancel it first</source>
        <translation>通道 %1 正在运行实验：请先取消</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="107"/>
        <source>close it (Loop: closed) to move with the design the controller runs</source>
        <translation>请闭合回路（回路：闭环），以控制器运行的设计移动</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="110"/>
        <source>no design is applied (Tune PID); the PI model&apos;s inverse can position it open loop (Loop: open, PI inverse)</source>
        <translation>未应用设计（PID 整定）；PI 模型的逆可开环定位（回路：开环，PI 逆）</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="114"/>
        <source>no design is applied (Tune PID) and no PI model is on the controller (Verify)</source>
        <translation>未应用设计（PID 整定），控制器中也没有 PI 模型（验证）</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="116"/>
        <source>channel %1: the loop is open: %2</source>
        <translation>通道 %1：回路为开环：%2</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="120"/>
        <source>channel %1: %2 nm is below the soft limit %3 nm</source>
        <translation>通道 %1：%2 nm 低于软限位 %3 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="123"/>
        <source>channel %1: %2 nm is above the soft limit %3 nm</source>
        <translation>通道 %1：%2 nm 高于软限位 %3 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="147"/>
        <location filename="../core/session/positioner.cpp" line="471"/>
        <source>there is no manipulator %1</source>
        <translation>没有操纵器 %1</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="178"/>
        <source>channel %1 is not in open loop through the PI inverse</source>
        <translation>通道 %1 不处于经 PI 逆的开环模式</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="180"/>
        <source>channel %1: %2 nm is beyond the soft limits %3 .. %4 nm</source>
        <translation>通道 %1：%2 nm 超出软限位 %3 .. %4 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="190"/>
        <source>channel %1: open loop through the PI inverse to %2 nm</source>
        <translation>通道 %1：经 PI 逆开环定位至 %2 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="192"/>
        <source>channel %1: open-loop position %2 nm refused: %3</source>
        <translation>通道 %1：开环位置 %2 nm 被拒绝：%3</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="221"/>
        <source>stopped by the operator</source>
        <translation>由操作员停止</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="226"/>
        <source>manipulator %1: stop refused: %2</source>
        <translation>操纵器 %1：停止被拒绝：%2</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="230"/>
        <source>manipulator %1 stopped</source>
        <translation>操纵器 %1 已停止</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="260"/>
        <source>not connected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="265"/>
        <source>channel %1 runs no design: apply one on Tune PID before closing its loop</source>
        <translation>通道 %1 没有设计：闭合回路前请在 PID 整定页应用一个设计</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="268"/>
        <source>channel %1 holds no PI model: fit one on Verify before positioning through its inverse</source>
        <translation>通道 %1 没有 PI 模型：经其逆定位前请在验证页拟合一个</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="285"/>
        <source>channel %1: loop %2</source>
        <translation>通道 %1：回路 %2</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="288"/>
        <source>channel %1: loop %2 refused: %3</source>
        <translation>通道 %1：回路 %2 被拒绝：%3</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="324"/>
        <source>not connected: the limits of channel %1 were not sent</source>
        <translation>未连接：通道 %1 的限位未发送</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="326"/>
        <source>channel %1: the lower limit (%2 nm) must be below the upper (%3 nm)</source>
        <translation>通道 %1：下限（%2 nm）必须低于上限（%3 nm）</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="329"/>
        <source>channel %1: the controller&apos;s settings are not read yet</source>
        <translation>通道 %1：尚未读取控制器的设置</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="341"/>
        <source>channel %1: soft limits %2 .. %3 nm</source>
        <translation>通道 %1：软限位 %2 .. %3 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="356"/>
        <source>Park</source>
        <translation>停放位</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="356"/>
        <source>Work</source>
        <translation>工作位</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="374"/>
        <location filename="../core/session/positioner.cpp" line="412"/>
        <source>no session is open</source>
        <translation>没有打开的会话</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="377"/>
        <source>manipulator %1: position &apos;%2&apos; stored at (%3, %4, %5) nm</source>
        <translation>操纵器 %1：位置“%2”已存储于 (%3, %4, %5) nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="387"/>
        <source>not connected: there is no present position to store</source>
        <translation>未连接：没有可存储的当前位置</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="444"/>
        <source>retract Z to %1 nm</source>
        <translation>Z 回退至 %1 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="450"/>
        <source>X, Y to (%1, %2) nm, Z held at %3 nm</source>
        <translation>X、Y 至 (%1, %2) nm，Z 保持在 %3 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="457"/>
        <source>Z to %1 nm</source>
        <translation>Z 至 %1 nm</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="474"/>
        <source>manipulator %1 is already going to a position: stop it first</source>
        <translation>操纵器 %1 正在前往某位置：请先停止</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="487"/>
        <source>manipulator %1: going to (%2, %3, %4) nm: %5</source>
        <translation>操纵器 %1：前往 (%2, %3, %4) nm：%5</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="515"/>
        <source>stage %1 was refused by the controller: %2</source>
        <translation>第 %1 阶段被控制器拒绝：%2</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="541"/>
        <source>stage %1 was refused: %2</source>
        <translation>第 %1 阶段被拒绝：%2</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="595"/>
        <source>the loop of channel %1 (%2) opened</source>
        <translation>通道 %1（%2）的回路已断开</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="606"/>
        <source>stage %1 is out of reach: an output sits at 0 V or 150 V off target</source>
        <translation>第 %1 阶段无法到达：某输出停在 0 V 或 150 V 且未到目标</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="613"/>
        <source>arrived</source>
        <translation>已到达</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="622"/>
        <source>manipulator %1: go-to %2: %3; where it is: %4</source>
        <translation>操纵器 %1：前往%2：%3；当前位置：%4</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="624"/>
        <source>done</source>
        <translation>完成</translation>
    </message>
    <message>
        <location filename="../core/session/positioner.cpp" line="624"/>
        <source>ended</source>
        <translation>结束</translation>
    </message>
</context>
<context>
    <name>piezo::session::RunFigures</name>
    <message>
        <location filename="../core/session/run_figures.cpp" line="224"/>
        <source>&lt;b&gt;Zero position %1&lt;/b&gt; (%2 counts), std %3, drift %4 (%5 over the run)%6 — %7 samples in %8</source>
        <translation>&lt;b&gt;零位 %1&lt;/b&gt;（%2 计数），标准差 %3，漂移 %4（整个运行中 %5）%6 — %8 内 %7 个样本</translation>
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
        <translation> &lt;span style=&apos;color:#b06000&apos;&gt;漂移警告&lt;/span&gt;</translation>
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
        <translation>静止时的读数及其均值</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="119"/>
        <location filename="../core/session/run_figures.cpp" line="239"/>
        <location filename="../core/session/run_figures.cpp" line="330"/>
        <location filename="../core/session/run_figures.cpp" line="456"/>
        <location filename="../core/session/run_figures.cpp" line="476"/>
        <source>time from the start [s]</source>
        <translation>自开始的时间 [s]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="239"/>
        <location filename="../core/session/run_figures.cpp" line="457"/>
        <source>displacement [nm]</source>
        <translation>位移 [nm]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="241"/>
        <source>readings</source>
        <translation>读数</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="251"/>
        <source>&lt;b&gt;y = %1&lt;/b&gt; (counts against DAC code u, eq. (2)), R² %2, RMSE %3 counts; hysteresis &lt;b&gt;%4% of range&lt;/b&gt;; %5 levels of %6</source>
        <translation>&lt;b&gt;y = %1&lt;/b&gt;（计数对 DAC 码 u，式 (2)），R² %2，均方根误差 %3 计数；迟滞 &lt;b&gt;%4% 量程&lt;/b&gt;；%5 / %6 个电平</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="263"/>
        <source>The sweep&apos;s branches and eq. (2)&apos;s line (Fig. 5)</source>
        <translation>扫描的上升与下降分支及式 (2) 的直线（图 5）</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="120"/>
        <location filename="../core/session/run_figures.cpp" line="264"/>
        <location filename="../core/session/run_figures.cpp" line="269"/>
        <source>output [V]</source>
        <translation>输出 [V]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="264"/>
        <location filename="../core/session/run_figures.cpp" line="331"/>
        <location filename="../core/session/run_figures.cpp" line="477"/>
        <source>sensor [counts]</source>
        <translation>传感器 [计数]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="265"/>
        <location filename="../core/session/run_figures.cpp" line="270"/>
        <source>ascending</source>
        <translation>上升支</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="266"/>
        <location filename="../core/session/run_figures.cpp" line="271"/>
        <source>descending</source>
        <translation>下降支</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="268"/>
        <source>The residuals of eq. (2)&apos;s line</source>
        <translation>式 (2) 直线的残差</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="269"/>
        <source>residual [counts]</source>
        <translation>残差 [计数]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="283"/>
        <source>fit (eq. 2)</source>
        <translation>拟合（式 2）</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="310"/>
        <source>Step %1 → %2 DAC codes: %3 → %4 counts, static gain &lt;b&gt;%5 counts/code&lt;/b&gt;; settling (%6% band) &lt;b&gt;%7&lt;/b&gt;%8; %9 samples at %10</source>
        <translation>阶跃 %1 → %2 DAC 码：%3 → %4 计数，静态增益 &lt;b&gt;%5 计数/码&lt;/b&gt;；调节时间（%6% 误差带）&lt;b&gt;%7&lt;/b&gt;%8；%9 个样本，采样间隔 %10</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="321"/>
        <source> (not settled before the end of the record)</source>
        <translation>（记录结束前未稳定）</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="329"/>
        <source>The step response with its settling band</source>
        <translation>阶跃响应及其稳定带</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="333"/>
        <location filename="../core/session/run_figures.cpp" line="336"/>
        <source>response</source>
        <translation>响应</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="342"/>
        <source>step</source>
        <translation>阶跃</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="345"/>
        <source>settled</source>
        <translation>已稳定</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="119"/>
        <source>The output</source>
        <translation>输出</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="121"/>
        <source>output</source>
        <translation>输出</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="303"/>
        <source>A step test recorded elsewhere and imported (piezoctl import): %1 samples; its record as the file gave it, without the figures a recorded test computes</source>
        <translation>在别处记录并导入的阶跃试验（piezoctl import）：%1 个采样；按文件原样保存的记录，不含记录的试验所计算的指标</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="328"/>
        <source>The step response</source>
        <translation>阶跃响应</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="331"/>
        <source>position [nm]</source>
        <translation>位置 [nm]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="352"/>
        <source>Worst error &lt;b&gt;%1% of range&lt;/b&gt; (eqs. (8)-(9)) over %2 targets</source>
        <translation>最大误差 &lt;b&gt;%1% 量程&lt;/b&gt;（式 (8)-(9)），共 %2 个目标</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="356"/>
        <location filename="../core/session/run_figures.cpp" line="360"/>
        <location filename="../core/session/run_figures.cpp" line="366"/>
        <source>target [counts]</source>
        <translation>目标 [计数]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="356"/>
        <source>input [code]</source>
        <translation>输入 [码]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="357"/>
        <source>measured [counts]</source>
        <translation>实测 [计数]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="357"/>
        <source>error [counts]</source>
        <translation>误差 [计数]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="358"/>
        <location filename="../core/session/run_figures.cpp" line="366"/>
        <source>error [% of range]</source>
        <translation>误差 [% 量程]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="359"/>
        <source>Target against measured (eqs. (8)-(9))</source>
        <translation>目标与测量值（式 (8)-(9)）</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="360"/>
        <source>output [counts]</source>
        <translation>输出 [计数]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="362"/>
        <source>target</source>
        <translation>目标</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="363"/>
        <location filename="../core/session/run_figures.cpp" line="419"/>
        <location filename="../core/session/run_figures.cpp" line="448"/>
        <location filename="../core/session/run_figures.cpp" line="464"/>
        <location filename="../core/session/run_figures.cpp" line="553"/>
        <source>measured</source>
        <translation>实测</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="365"/>
        <source>The error at each target</source>
        <translation>各目标处的误差</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="368"/>
        <source>error</source>
        <translation>误差</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="392"/>
        <source>PID Kp %1, Ki %2, Kd %3, N %4 on the device; prediction off by &lt;b&gt;%5 nm RMS&lt;/b&gt; (max %6 nm); model: %7</source>
        <translation>设备上 PID Kp %1、Ki %2、Kd %3、N %4；预测偏差 &lt;b&gt;%5 nm（均方根）&lt;/b&gt;（最大 %6 nm）；模型：%7</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="406"/>
        <source>rise time [s]</source>
        <translation>上升时间 [s]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="407"/>
        <source>overshoot [%]</source>
        <translation>超调量 [%]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="408"/>
        <source>undershoot [%]</source>
        <translation>下冲量 [%]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="409"/>
        <source>settling 2% [s]</source>
        <translation>调节时间 2% [s]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="411"/>
        <source>steady-state error [nm]</source>
        <translation>稳态误差 [nm]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="412"/>
        <source>IAE</source>
        <translation>IAE</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="414"/>
        <source>tracking RMS [% of span]</source>
        <translation>跟踪均方根误差 [% 跨度]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="416"/>
        <source>tracking max [% of span]</source>
        <translation>跟踪最大误差 [% 跨度]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="417"/>
        <source>max output [V]</source>
        <translation>最大输出 [V]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="419"/>
        <source>figure</source>
        <translation>指标</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="420"/>
        <location filename="../core/session/run_figures.cpp" line="450"/>
        <source>predicted</source>
        <translation>预测</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="434"/>
        <source>Measured over predicted, about the rest position</source>
        <translation>测量与预测对比（相对静止位置）</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="435"/>
        <source>time [s]</source>
        <translation>时间 [s]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="436"/>
        <source>position about rest [counts]</source>
        <translation>相对静止位置的位置 [计数]</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="445"/>
        <source>reference</source>
        <translation>参考信号</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="455"/>
        <source>Measured and setpoint</source>
        <translation>测量值与设定值</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="459"/>
        <source>setpoint</source>
        <translation>设定值</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="480"/>
        <source>The stored table cannot be read: %1</source>
        <translation>无法读取已保存的表格：%1</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="481"/>
        <location filename="../core/session/run_figures.cpp" line="575"/>
        <source>The record</source>
        <translation>记录</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="482"/>
        <location filename="../core/session/run_figures.cpp" line="576"/>
        <source>recorded</source>
        <translation>已记录</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="499"/>
        <source>Recommended &lt;b&gt;%1&lt;/b&gt;: fit %2 %, R² %3 % on %4 samples at %5 s. %6</source>
        <translation>推荐 &lt;b&gt;%1&lt;/b&gt;：拟合 %2 %，R² %3 %，%4 个采样，间隔 %5 秒。%6</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="508"/>
        <source>No stable model to recommend, %1 samples at %2 s.</source>
        <translation>没有可推荐的稳定模型，%1 个采样，间隔 %2 秒。</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="512"/>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="512"/>
        <source>structure</source>
        <translation>结构</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="512"/>
        <source>G(s)</source>
        <translation>G(s)</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="513"/>
        <source>fit %</source>
        <translation>拟合度 %</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="513"/>
        <source>R² %</source>
        <translation>R² %</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="515"/>
        <source>validation fit %</source>
        <translation>验证拟合 %</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="515"/>
        <source>validation R² %</source>
        <translation>验证 R² %</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="517"/>
        <source>remarks</source>
        <translation>备注</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="522"/>
        <source>recommended</source>
        <translation>推荐</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="524"/>
        <source>unstable</source>
        <translation>不稳定</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="526"/>
        <source>non-minimum-phase</source>
        <translation>非最小相位</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="538"/>
        <source>Fit %: 100 (1 − |y − ŷ| / |y − mean y|), NRMSE as MATLAB&apos;s compare; it ranks and recommends. R² %: 100 (1 − |y − ŷ|² / |y − mean y|²), the coefficient of determination: the paper&apos;s fitting rate, as far as its numbers show. Ranked by fit%1: %2. Ranked by %3: %4.</source>
        <translation>拟合 %：100 (1 − |y − ŷ| / |y − ȳ|)，即归一化均方根误差拟合度，用于排序和推荐。R² %：100 (1 − |y − ŷ|² / |y − ȳ|²)，决定系数：就论文的数字来看，即论文的拟合率。按拟合度排序%1：%2。按 %3 排序：%4。</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="543"/>
        <source> (validation)</source>
        <translation>（验证）</translation>
    </message>
    <message>
        <location filename="../core/session/run_figures.cpp" line="550"/>
        <source>The step record and the recommended model&apos;s output</source>
        <translation>阶跃记录与推荐模型的输出</translation>
    </message>
</context>
<context>
    <name>piezo::session::SessionReport</name>
    <message>
        <location filename="../core/session/session_report.cpp" line="73"/>
        <source>%1 — channel %2 (%3), run %4</source>
        <translation>%1 — 通道 %2（%3），运行 %4</translation>
    </message>
    <message>
        <location filename="../core/session/session_report.cpp" line="91"/>
        <source>%1 (%2): G(s) = %3, fit %4 %, R² %5 %</source>
        <translation>%1（%2）：G(s) = %3，拟合度 %4 %，R² %5 %</translation>
    </message>
    <message>
        <location filename="../core/session/session_report.cpp" line="102"/>
        <source>Model and PID trials — channel %1 (%2)</source>
        <translation>模型与 PID 试验 — 通道 %1（%2）</translation>
    </message>
</context>
<context>
    <name>piezo::ui::AxisBar</name>
    <message>
        <location filename="../ui/widgets/axis_bar.cpp" line="33"/>
        <source>output %1 V of 0-150 V; position %2 nm on %3 .. %4 nm%5</source>
        <translation>输出 %1 V（0-150 V）；位置 %2 nm，行程 %3 .. %4 nm%5</translation>
    </message>
    <message>
        <location filename="../ui/widgets/axis_bar.cpp" line="39"/>
        <source> (the soft limits)</source>
        <translation>（软限位）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/axis_bar.cpp" line="40"/>
        <source> (no soft limits set)</source>
        <translation>（未设软限位）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/axis_bar.cpp" line="41"/>
        <source>not connected</source>
        <translation>未连接</translation>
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
        <translation>通道</translation>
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
        <translation>回路</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="25"/>
        <source>Seq</source>
        <translation>序列</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="27"/>
        <source>closed: the servo loop holds the position; open: the output is set directly</source>
        <translation>闭环：伺服回路保持位置；开环：直接设定输出</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="53"/>
        <source>Channel %1: manipulator %2, axis %3</source>
        <translation>通道 %1：操作器 %2，轴 %3</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="41"/>
        <location filename="../ui/widgets/channel_overview.cpp" line="113"/>
        <source>closed</source>
        <translation>闭环</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="113"/>
        <source>open</source>
        <translation>开环</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="120"/>
        <source>a sequence or an experiment is running</source>
        <translation>序列或实验正在运行</translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="120"/>
        <source>idle</source>
        <translation>空闲</translation>
    </message>
</context>
<context>
    <name>piezo::ui::DeviceBar</name>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="22"/>
        <source>Baseline: the paper&apos;s gains</source>
        <translation>基准：论文中的增益</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="23"/>
        <source>Baseline: the applied gains</source>
        <translation>基准：已应用的增益</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="24"/>
        <source>What the prediction is compared with</source>
        <translation>预测所对比的对象</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="25"/>
        <source>&amp;Apply to device</source>
        <translation>应用到设备(&amp;A)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="26"/>
        <source>Send the gains to the channel&apos;s servo, bumpless (Ctrl+Shift+A)</source>
        <translation>将增益发送到该通道的伺服，无扰切换（Ctrl+Shift+A）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="28"/>
        <source>Re&amp;vert</source>
        <translation>还原(&amp;G)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="28"/>
        <source>Back to the gains the device runs</source>
        <translation>恢复为设备正在运行的增益</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="29"/>
        <source>&amp;Run closed-loop step</source>
        <translation>运行闭环阶跃(&amp;L)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="30"/>
        <source>The closed-loop test with these gains; the measured response is drawn over the prediction (Ctrl+R)</source>
        <translation>以这些增益进行闭环测试；实测响应绘制在预测曲线之上（Ctrl+R）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="51"/>
        <source>No prediction: %1</source>
        <translation>无法预测：%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="53"/>
        <source>&lt;b&gt;Unstable loop&lt;/b&gt;: these gains cannot be applied</source>
        <translation>&lt;b&gt;回路不稳定&lt;/b&gt;：无法应用这些增益</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="55"/>
        <source>The device&apos;s gains are not known yet (not connected)</source>
        <translation>设备的增益尚不可知（未连接）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="57"/>
        <source>&lt;b&gt;Edited&lt;/b&gt;: not applied yet (highlighted)</source>
        <translation>&lt;b&gt;已编辑&lt;/b&gt;：尚未应用（已高亮显示）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="60"/>
        <source>The device runs these gains with a reference path: Apply runs them without it</source>
        <translation>设备以这些参数并带参考路径运行：应用后将不带参考路径运行</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="64"/>
        <source>The device runs these gains without this reference path: Apply sends it (highlighted)</source>
        <translation>设备以这些参数运行，但未带此参考路径：应用将发送它（已高亮显示）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="67"/>
        <source>The device runs these gains and this reference path</source>
        <translation>设备正以这些参数和此参考路径运行</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/device_bar.cpp" line="69"/>
        <source>The device runs these gains</source>
        <translation>设备正在运行这些增益</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ExperimentPage</name>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="60"/>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="94"/>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="95"/>
        <source>Run the experiment on the selected channel (Ctrl+R)</source>
        <translation>在所选通道上运行实验（Ctrl+R）</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="97"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="98"/>
        <source>Stop the run; the channel goes to 0 V in open loop and the data so far is kept (Ctrl+.)</source>
        <translation>停止运行；通道进入 0 V 开环状态，已测得的数据予以保留（Ctrl+.）</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="101"/>
        <source>Run again</source>
        <translation>再次运行</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="102"/>
        <source>Run once more with the parameters of the last run</source>
        <translation>用上一次运行的参数再运行一次</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="103"/>
        <source>Defaults</source>
        <translation>默认值</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="103"/>
        <source>The paper&apos;s values</source>
        <translation>论文中的数值</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="82"/>
        <source>Paper&apos;s gains</source>
        <translation>论文的增益</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="83"/>
        <source>The paper&apos;s experiment: Kp 0.25, Ki 0.005, Kd 1, N 100, no reference path, no inverse (the other fields stay as they are)</source>
        <translation>论文的实验：Kp 0.25、Ki 0.005、Kd 1、N 100，无参考路径，无逆模型（其他字段保持不变）</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="115"/>
        <source>Idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="132"/>
        <source>device time [s]</source>
        <translation>设备时间 [s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="132"/>
        <source>displacement [nm]</source>
        <translation>位移 [nm]</translation>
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
        <translation>输出 [V]</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="135"/>
        <source>displacement</source>
        <translation>位移</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="137"/>
        <source>output</source>
        <translation>输出</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="144"/>
        <source>Live data of this run</source>
        <translation>本次运行的实时数据</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="145"/>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="192"/>
        <source>Start a run to see its result here; stored runs are on the Session page.</source>
        <translation>开始一次运行即可在此查看其结果；已保存的运行位于“会话”页。</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="200"/>
        <source>Channel &lt;b&gt;%1 (%2)&lt;/b&gt; — choose another in the channel overview</source>
        <translation>通道 &lt;b&gt;%1（%2）&lt;/b&gt; — 可在通道概览中选择其他通道</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="256"/>
        <source>The design channel %1 runs: its gains and reference path, through the PI inverse</source>
        <translation>通道 %1 正在运行的设计：其增益和参考路径，经 PI 逆模型</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="258"/>
        <source>The design channel %1 runs: its gains and reference path</source>
        <translation>通道 %1 正在运行的设计：其增益和参考路径</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="260"/>
        <source>The design channel %1 runs: its gains, through the PI inverse</source>
        <translation>通道 %1 正在运行的设计：其增益，经 PI 逆模型</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="261"/>
        <source>The design channel %1 runs: its gains</source>
        <translation>通道 %1 正在运行的设计：其增益</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="264"/>
        <source>; predicted with %1 (%2), the model it controls with</source>
        <translation>；预测使用 %1（%2），即其控制所用的模型</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="281"/>
        <source>The paper&apos;s gains (section IV-C), without a reference path</source>
        <translation>论文的增益（第 IV-C 节），无参考路径</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="296"/>
        <source>Not connected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="297"/>
        <source>This channel is running an experiment</source>
        <translation>该通道正在运行实验</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="300"/>
        <source>Run on channel %1 (Ctrl+R)</source>
        <translation>在通道 %1 上运行（Ctrl+R）</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="317"/>
        <source>Running…</source>
        <translation>正在运行…</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="320"/>
        <source>Not started: %1</source>
        <translation>未启动：%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="327"/>
        <source>Running on channel %1 (run %2)…</source>
        <translation>正在通道 %1 上运行（运行 %2）…</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="332"/>
        <source>%1 — ETA %2</source>
        <translation>%1 — 预计剩余 %2</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="360"/>
        <source>Completed: run %1 on channel %2, stored in the session</source>
        <translation>已完成：通道 %2 上的运行 %1，已保存到会话</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="370"/>
        <source>Cancelled: %1</source>
        <translation>已取消：%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="370"/>
        <source>&lt;b&gt;Failed:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;失败：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="372"/>
        <source> — the channel is left at 0 V in open loop; what was measured is kept in run %1 (%2 samples). &quot;Run again&quot; repeats it with the same parameters.</source>
        <translation> — 通道保持在 0 V 开环状态；已测得的数据保存在运行 %1 中（%2 个样本）。“再次运行”将以相同参数重复该运行。</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="377"/>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="378"/>
        <source>The run failed: %1</source>
        <translation>运行失败：%1</translation>
    </message>
</context>
<context>
    <name>piezo::ui::GainEditor</name>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="16"/>
        <source>Gains (codes per count, s)</source>
        <translation>增益（码/计数，s）</translation>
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
        <translation>K&amp;d</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="19"/>
        <source>&amp;N</source>
        <translation>&amp;N</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="21"/>
        <source>Proportional gain, codes per count</source>
        <translation>比例增益，码/计数</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="22"/>
        <source>Integral gain, codes per count and second</source>
        <translation>积分增益，码/(计数·秒)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="23"/>
        <source>Derivative gain, codes s per count</source>
        <translation>微分增益，码·秒/计数</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="24"/>
        <source>Derivative filter corner, rad/s: D(s) = Kd s / (1 + s/N)</source>
        <translation>微分滤波器转折频率，rad/s：D(s) = Kd s / (1 + s/N)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="37"/>
        <source>%1, logarithmic</source>
        <translation>%1，对数刻度</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="58"/>
        <source>Advanced</source>
        <translation>高级</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="76"/>
        <source>Setpoint weight of P: kp (b r - y); 1 = the error</source>
        <translation>P 的设定值权重：kp (b r - y)；1 = 误差</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="78"/>
        <source>Setpoint weight of D: 1 = the error (the paper&apos;s C(s)), 0 = the derivative of the measurement only (no kick on a setpoint step)</source>
        <translation>D 的设定值权重：1 = 误差（论文中的 C(s)），0 = 仅对测量值微分（设定值阶跃时无微分冲击）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="80"/>
        <source>&amp;b (P weight)</source>
        <translation>&amp;b（P 权重）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="81"/>
        <source>&amp;c (D weight)</source>
        <translation>&amp;c（D 权重）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="83"/>
        <source>back-calculation (the device&apos;s)</source>
        <translation>反计算法（设备所用）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="85"/>
        <source>clamping (prediction only)</source>
        <translation>积分钳位（仅用于预测）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="86"/>
        <source>none (prediction only)</source>
        <translation>无（仅用于预测）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="88"/>
        <source>The device&apos;s servo integrates with back-calculation; the other choices show what it buys</source>
        <translation>设备的伺服采用反计算法进行积分；其他选项用于显示其效果</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/gain_editor.cpp" line="91"/>
        <source>Anti-&amp;windup</source>
        <translation>抗积分饱和(&amp;W)</translation>
    </message>
</context>
<context>
    <name>piezo::ui::IdentificationPage</name>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="48"/>
        <source>&lt;b&gt;Identification&lt;/b&gt; — TABLE I of the paper (section III-B)</source>
        <translation>&lt;b&gt;辨识&lt;/b&gt; — 论文中的表 I（第 III-B 节）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="56"/>
        <source>I&amp;dentify</source>
        <translation>辨识(&amp;B)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="57"/>
        <source>Fit every structure to the selected range (Ctrl+R)</source>
        <translation>将所有结构拟合到所选范围（Ctrl+R）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="59"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="60"/>
        <source>Stop the fit; the table shown stays (Ctrl+.)</source>
        <translation>停止拟合；当前显示的表格保持不变（Ctrl+.）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="184"/>
        <source>%v / %m structures</source>
        <translation>%v / %m 个结构</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="69"/>
        <source>nothing fitted yet</source>
        <translation>尚未拟合</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="97"/>
        <source>cancelling…</source>
        <translation>正在取消…</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="144"/>
        <source>select a record with at least 10 samples first</source>
        <translation>请先选择至少包含 10 个样本的记录</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="155"/>
        <source>validation record: %1</source>
        <translation>验证记录：%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="178"/>
        <source>%1 fitted (%2 of %3)</source>
        <translation>已拟合 %1（%2/%3）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="186"/>
        <source>fitting %1 structures to %2 samples…</source>
        <translation>正在将 %1 个结构拟合到 %2 个样本…</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="206"/>
        <source>identification failed: %1</source>
        <translation>辨识失败：%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="218"/>
        <source>cancelled: %1 of the structures were fitted; nothing changed</source>
        <translation>已取消：已拟合 %1 个结构；结果未作更改</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="227"/>
        <source>%1 structures fitted in %2 s; the window never paused longer than %3 ms</source>
        <translation>%2 s 内拟合了 %1 个结构；窗口的停顿从未超过 %3 ms</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification_page.cpp" line="259"/>
        <source>%1 is the active model of channel %2</source>
        <translation>%1 是通道 %2 的当前模型</translation>
    </message>
</context>
<context>
    <name>piezo::ui::LiveView</name>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="41"/>
        <location filename="../ui/plots/live_view.cpp" line="232"/>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="42"/>
        <source>Freeze the view; the data keep arriving (Space)</source>
        <translation>冻结视图；数据继续接收（空格键）</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="46"/>
        <source>History</source>
        <translation>历史</translation>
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
        <translation>1 分钟</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="51"/>
        <source>2 min</source>
        <translation>2 分钟</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="52"/>
        <source>5 min</source>
        <translation>5 分钟</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="52"/>
        <source>10 min</source>
        <translation>10 分钟</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="56"/>
        <source>Left axis</source>
        <translation>左轴</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="59"/>
        <location filename="../ui/plots/live_view.cpp" line="124"/>
        <location filename="../ui/plots/live_view.cpp" line="249"/>
        <source>displacement [nm]</source>
        <translation>位移 [nm]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="60"/>
        <location filename="../ui/plots/live_view.cpp" line="249"/>
        <source>sensor [counts]</source>
        <translation>传感器 [计数]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="67"/>
        <location filename="../ui/plots/live_view.cpp" line="195"/>
        <source>Channels</source>
        <translation>通道</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="69"/>
        <source>The channels drawn: the selected one, and any others checked here</source>
        <translation>绘制的通道：所选通道以及此处勾选的其他通道</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="73"/>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="90"/>
        <source>%1 /s</source>
        <translation>%1 /秒</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="91"/>
        <location filename="../ui/plots/live_view.cpp" line="202"/>
        <source>Records per second of each live channel (device time)</source>
        <translation>每个实时通道每秒的记录数（设备时间）</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="110"/>
        <location filename="../ui/plots/live_view.cpp" line="356"/>
        <source>%1 counts   %2 V
t = %3 s</source>
        <translation>%1 计数   %2 V
t = %3 s</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="123"/>
        <source>device time [s]</source>
        <translation>设备时间 [s]</translation>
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
        <translation>所选通道的实时位移与输出</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="128"/>
        <source>output [V]</source>
        <translation>输出 [V]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="194"/>
        <source>Channels (%1)</source>
        <translation>通道（%1）</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="200"/>
        <source>limited by the link</source>
        <translation>受链路限制</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="218"/>
        <source>%1 min</source>
        <translation>%1 分钟</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="218"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="232"/>
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="266"/>
        <source>%1 displacement</source>
        <translation>%1 位移</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="269"/>
        <source>%1 output</source>
        <translation>%1 输出</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="297"/>
        <source>Channel %1 (%2)</source>
        <translation>通道 %1（%2）</translation>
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
        <translation>%1 … %2（松开后以当前值为中心）</translation>
    </message>
</context>
<context>
    <name>piezo::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="72"/>
        <source>Control: this window</source>
        <translation>控制权：本窗口</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="73"/>
        <source>Read-only: another host holds control</source>
        <translation>只读：另一台主机持有控制权</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="81"/>
        <source>run %1 %2 %3% %4</source>
        <translation>运行 %1 %2 %3% %4</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="85"/>
        <source>ETA %1 s</source>
        <translation>预计剩余 %1 s</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="91"/>
        <source>completed</source>
        <translation>已完成</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="92"/>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="93"/>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="95"/>
        <source>run %1 %2 %3</source>
        <translation>运行 %1 %2 %3</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="126"/>
        <source>Connection</source>
        <translation>连接</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="129"/>
        <source> Controller </source>
        <translation> 控制器 </translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="132"/>
        <source>sim[?profile=paper&amp;speed=10&amp;seed=1], tcp://HOST[:PORT] or serial:/dev/ttyUSB0[?baud=115200]</source>
        <translation>sim[?profile=paper&amp;speed=10&amp;seed=1]、tcp://HOST[:PORT] 或 serial:/dev/ttyUSB0[?baud=115200]</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="136"/>
        <location filename="../ui/main_window.cpp" line="485"/>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="164"/>
        <source>The operator&apos;s day, in order; any step can be opened at any time (Ctrl+1 … Ctrl+9, Ctrl+0)</source>
        <translation>操作员一天的工作顺序；任何步骤可随时打开（Ctrl+1 … Ctrl+9，Ctrl+0）</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="200"/>
        <source>&amp;Online model</source>
        <translation>在线模型(&amp;O)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="201"/>
        <source>Re-identify the active structure on a sliding window of the live record (drift of the stack)</source>
        <translation>在实时记录的滑动窗口上重新辨识当前结构（驱动器的漂移）</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="217"/>
        <source>Live</source>
        <translation>实时</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="219"/>
        <source>Position</source>
        <translation>定位</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="225"/>
        <source>Initialize</source>
        <translation>初始化</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="226"/>
        <source>Sweep</source>
        <translation>扫描</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="227"/>
        <source>Step test</source>
        <translation>阶跃测试</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="229"/>
        <source>Identify</source>
        <translation>辨识</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="230"/>
        <source>Verify</source>
        <translation>验证</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="232"/>
        <source>Tune PID</source>
        <translation>PID 整定</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="233"/>
        <source>Closed loop</source>
        <translation>闭环</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="240"/>
        <source>Session</source>
        <translation>会话</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="249"/>
        <source>Export the result plot…</source>
        <translation>导出结果图…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="252"/>
        <source>Export this run (CSV + JSON)…</source>
        <translation>导出本次运行（CSV + JSON）…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="255"/>
        <source>No run on this page yet</source>
        <translation>本页尚无运行</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="288"/>
        <source>Channels</source>
        <translation>通道</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="292"/>
        <source>Output</source>
        <translation>输出</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="300"/>
        <source>Events</source>
        <translation>事件</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="304"/>
        <source>Live view</source>
        <translation>实时视图</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="324"/>
        <source>Ready</source>
        <translation>就绪</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="328"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="329"/>
        <source>&amp;New session</source>
        <translation>新建会话(&amp;N)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="334"/>
        <source>&amp;Open session…</source>
        <translation>打开会话(&amp;O)…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="336"/>
        <source>Open session</source>
        <translation>打开会话</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="337"/>
        <source>Sessions (*.sqlite *.db);;All files (*)</source>
        <translation>会话 (*.sqlite *.db);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="341"/>
        <source>&amp;Recent sessions</source>
        <translation>最近的会话(&amp;R)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="343"/>
        <source>&amp;Import step record (CSV)…</source>
        <translation>导入阶跃记录 (CSV)(&amp;I)…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="345"/>
        <source>Import a step record</source>
        <translation>导入阶跃记录</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="345"/>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV 文件 (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="351"/>
        <source>Export selected &amp;run…</source>
        <translation>导出所选运行(&amp;E)…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="354"/>
        <source>Select a run on the Session page first</source>
        <translation>请先在“会话”页选择一次运行</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="356"/>
        <source>Export &amp;session…</source>
        <translation>导出会话(&amp;S)…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="357"/>
        <source>Export &amp;plot…</source>
        <translation>导出图(&amp;P)…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="359"/>
        <source>Session &amp;report (PDF)…</source>
        <translation>会话报告 (PDF)(&amp;T)…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="361"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="363"/>
        <source>&amp;Device</source>
        <translation>设备(&amp;D)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="364"/>
        <source>&amp;Connect</source>
        <translation>连接(&amp;C)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="366"/>
        <source>&amp;Disconnect</source>
        <translation>断开(&amp;D)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="368"/>
        <source>Controller &amp;address</source>
        <translation>控制器地址(&amp;A)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="373"/>
        <source>Emergency &amp;stop</source>
        <translation>急停(&amp;S)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="375"/>
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="379"/>
        <source>Start %1</source>
        <translation>开始%1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="386"/>
        <source>Cancel every run</source>
        <translation>取消所有运行</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="388"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="396"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="397"/>
        <source>&amp;About PiezoDesk</source>
        <translation>关于 PiezoDesk(&amp;A)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="399"/>
        <source>PiezoDesk %1 — operator application for nanoscale piezo actuators; user guide: docs/user-guide.md</source>
        <translation>PiezoDesk %1 — 纳米级压电陶瓷驱动器操作软件；用户指南：docs/user-guide.md</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="422"/>
        <source>PiezoDesk</source>
        <translation>PiezoDesk</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="423"/>
        <source>%1 — PiezoDesk</source>
        <translation>%1 — PiezoDesk</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="424"/>
        <source>session: %1</source>
        <translation>会话：%1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="484"/>
        <source>Disconnected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="489"/>
        <source>Connecting…</source>
        <translation>正在连接…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="490"/>
        <location filename="../ui/main_window.cpp" line="495"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="494"/>
        <source>Link lost: reconnecting…</source>
        <translation>链路中断：正在重新连接…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="500"/>
        <source>Connected: %1</source>
        <translation>已连接：%1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="502"/>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="522"/>
        <source>This page has no plot to export</source>
        <translation>本页没有可导出的图</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="530"/>
        <source>Export plot</source>
        <translation>导出图</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="531"/>
        <source>PNG (*.png);;SVG (*.svg);;PDF (*.pdf)</source>
        <translation>PNG (*.png);;SVG (*.svg);;PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="536"/>
        <source>Plot size</source>
        <translation>图的尺寸</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="536"/>
        <source>Width x height in mm (96 dpi):</source>
        <translation>宽 x 高，单位 mm（96 dpi）：</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="545"/>
        <source>plot written to %1 (%2 x %3 mm)</source>
        <translation>图已写入 %1（%2 x %3 mm）</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="554"/>
        <source>Session report</source>
        <translation>会话报告</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="557"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="563"/>
        <source>report written to %1 (%2 pages)</source>
        <translation>报告已写入 %1（%2 页）</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="572"/>
        <source>Export the session into a folder</source>
        <translation>将会话导出到文件夹</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="578"/>
        <source>session exported: %1 files in %2</source>
        <translation>会话已导出：%1 个文件，位于 %2</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="597"/>
        <source>An experiment is running</source>
        <translation>有实验正在运行</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="598"/>
        <source>Closing the window cancels the running experiment; its channel goes to 0 V in open loop and the data measured so far is kept. Close anyway?</source>
        <translation>关闭窗口将取消正在运行的实验；其通道将进入 0 V 开环状态，已测得的数据予以保留。仍要关闭吗？</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ManipulatorPanel</name>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="54"/>
        <source>Stored positions</source>
        <translation>存储的位置</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="55"/>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="96"/>
        <source>Coarse</source>
        <translation>粗动</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="56"/>
        <source>Limits and image</source>
        <translation>限位与图像</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="64"/>
        <source>M%1 go-to, stage %2 of %3: %4</source>
        <translation>M%1 前往，第 %2/%3 阶段：%4</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="94"/>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="496"/>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="616"/>
        <source>Axis</source>
        <translation>轴</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="94"/>
        <source>Position (nm)</source>
        <translation>位置 (nm)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="94"/>
        <source>Target (nm)</source>
        <translation>目标 (nm)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="95"/>
        <source>Loop</source>
        <translation>回路</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="95"/>
        <source>On target</source>
        <translation>到位</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="95"/>
        <source>Output · travel</source>
        <translation>输出 · 行程</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="95"/>
        <source>Jog</source>
        <translation>点动</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="112"/>
        <source>channel %1 (%2)</source>
        <translation>通道 %1（%2）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="123"/>
        <source>nm</source>
        <translation>nm</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="126"/>
        <source>Target in nm; Enter (or Go) moves the axis along its trajectory</source>
        <translation>目标（nm）；回车（或“执行”）使该轴沿轨迹移动</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="128"/>
        <source>Go</source>
        <translation>执行</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="137"/>
        <source>open: volts; closed: the design the controller runs (Tune PID); open, PI inverse: positions open loop through the PI model (Verify)</source>
        <translation>开环：电压；闭环：控制器运行的设计（PID 整定）；开环，PI 逆：经 PI 模型开环定位（验证）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="158"/>
        <source>Jog %1 down by the jog step</source>
        <translation>将 %1 按点动步长减小</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="159"/>
        <source>Jog %1 up by the jog step</source>
        <translation>将 %1 按点动步长增加</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="163"/>
        <source>The coarse axis&apos;s step count since zeroed and its estimate (count × the nominal step length): open loop</source>
        <translation>粗动轴自清零以来的步数及其估计（步数 × 标称步长）：开环</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="184"/>
        <source>Go X, Y, Z</source>
        <translation>执行 X、Y、Z</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="185"/>
        <source>Moves the three axes to their targets along one straight line (an empty target: that axis stays)</source>
        <translation>沿一条直线将三轴移至各自目标（目标为空：该轴不动）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="187"/>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="514"/>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="188"/>
        <source>Cancel: the three axes decelerate and hold, a go-to and the coarse runs of this manipulator stop</source>
        <translation>取消：三轴减速并保持，该操纵器的前往序列和粗动运行停止</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="193"/>
        <source>Jog step</source>
        <translation>点动步长</translation>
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
        <translation>该操纵器在扫描电镜图像中的旋转角：方向键和俯视图以图像坐标系工作</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="254"/>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="278"/>
        <source>M%1 %2: the target &apos;%3&apos; is not a number of nm</source>
        <translation>M%1 %2：目标“%3”不是纳米数值</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="265"/>
        <source>M%1 %2: moving to %3 nm</source>
        <translation>M%1 %2：移动至 %3 nm</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="286"/>
        <source>M%1: moving to (%2, %3, %4) nm</source>
        <translation>M%1：移动至 (%2, %3, %4) nm</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="344"/>
        <source>open loop: no on-target test</source>
        <translation>开环：无到位检测</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="345"/>
        <source>on target</source>
        <translation>到位</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="346"/>
        <source>moving</source>
        <translation>移动中</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="347"/>
        <source>not on target</source>
        <translation>未到位</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="373"/>
        <source>name</source>
        <translation>名称</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="374"/>
        <source>Save current as</source>
        <translation>将当前位置存为</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="375"/>
        <source>Go to</source>
        <translation>前往</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="376"/>
        <source>Safe order: Z retracts first, then X and Y, then Z to the position</source>
        <translation>安全顺序：先回退 Z，再移动 X 和 Y，最后 Z 到位</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="377"/>
        <source>Rename</source>
        <translation>重命名</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="378"/>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="389"/>
        <source>Retract Z first by</source>
        <translation>先将 Z 回退</translation>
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
        <translation>M%1：请先输入位置名称</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="421"/>
        <source>M%1: position &apos;%2&apos; stored</source>
        <translation>M%1：位置“%2”已存储</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="427"/>
        <source>M%1: select a position to rename</source>
        <translation>M%1：请选择要重命名的位置</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="436"/>
        <source>M%1: select a position to delete</source>
        <translation>M%1：请选择要删除的位置</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="452"/>
        <source>%1  (%2, %3, %4) µm</source>
        <translation>%1  (%2, %3, %4) µm</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="465"/>
        <source>Select a position: the order Go to runs is shown here.</source>
        <translation>选择一个位置：此处显示“前往”的执行顺序。</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="475"/>
        <source>Go to &apos;%1&apos; runs: %2</source>
        <translation>前往“%1”的顺序：%2</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="482"/>
        <source>M%1: select a position to go to</source>
        <translation>M%1：请选择要前往的位置</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="496"/>
        <source>Steps</source>
        <translation>步数</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="497"/>
        <source>Frequency</source>
        <translation>频率</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="497"/>
        <source>Amplitude</source>
        <translation>幅值</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="497"/>
        <source>nm / step</source>
        <translation>nm / 步</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="515"/>
        <source>Step the coarse axis backward by the number of steps</source>
        <translation>粗动轴按步数后退</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="516"/>
        <source>Step the coarse axis forward by the number of steps</source>
        <translation>粗动轴按步数前进</translation>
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
        <translation>估计所用的标称步长：由一次运行标定（N 步使工具在图像中移动 D µm：D × 1000 / N）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="556"/>
        <source>Open loop: the controller times and counts the steps; nothing measures the slider. The estimate is the count times the step length.</source>
        <translation>开环：控制器定时并计数步数，没有传感器测量滑块。估计值为步数乘以步长。</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="568"/>
        <source>M%1 coarse %2: %3</source>
        <translation>M%1 粗动 %2：%3</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="570"/>
        <source>M%1 coarse %2: %3 steps</source>
        <translation>M%1 粗动 %2：%3 步</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="603"/>
        <source>%1 steps ≈ %2 µm%3</source>
        <translation>%1 步 ≈ %2 µm%3</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="606"/>
        <source> …</source>
        <translation> …</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="617"/>
        <source>Lower limit</source>
        <translation>下限</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="618"/>
        <source>Upper limit</source>
        <translation>上限</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="635"/>
        <source>Send limits to the controller</source>
        <translation>将限位发送到控制器</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="636"/>
        <source>The controller refuses a move, a step or an open-loop output beyond them (±1000000 nm: none)</source>
        <translation>控制器拒绝超出限位的移动、阶跃或开环输出（±1000000 nm：无限位）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="639"/>
        <source>Image rotation</source>
        <translation>图像旋转</translation>
    </message>
    <message>
        <location filename="../ui/widgets/manipulator_panel.cpp" line="653"/>
        <source>M%1: limits sent</source>
        <translation>M%1：限位已发送</translation>
    </message>
</context>
<context>
    <name>piezo::ui::MetricsTable</name>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="30"/>
        <source>Predicted and measured figures</source>
        <translation>预测与实测指标</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="31"/>
        <source>Predicted</source>
        <translation>预测</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="31"/>
        <source>Baseline</source>
        <translation>基准</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="31"/>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="79"/>
        <source>Measured</source>
        <translation>实测</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="32"/>
        <source>Rise 10-90%</source>
        <translation>上升时间 10-90%</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="32"/>
        <source>Overshoot</source>
        <translation>超调量</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="32"/>
        <source>Undershoot</source>
        <translation>下冲量</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="33"/>
        <source>Settling 2%</source>
        <translation>调节时间 2%</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="33"/>
        <source>IAE</source>
        <translation>IAE</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="33"/>
        <source>Peak u</source>
        <translation>u 峰值</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="33"/>
        <source>Gain margin</source>
        <translation>幅值裕度</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="34"/>
        <source>Phase margin</source>
        <translation>相位裕度</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="34"/>
        <source>Ms</source>
        <translation>Ms</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="34"/>
        <source>Stable</source>
        <translation>稳定</translation>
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
        <translation>饱和%1s</translation>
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
        <translation>是</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="74"/>
        <source>NO</source>
        <translation>否</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="78"/>
        <source>Trial %1</source>
        <translation>试验 %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="92"/>
        <source>at 0 and at 65535 codes</source>
        <translation>于 0 和 65535 码</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="93"/>
        <source>at 65535 codes</source>
        <translation>于 65535 码</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="94"/>
        <source>at 0 codes</source>
        <translation>于 0 码</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="95"/>
        <source>in the slew limit</source>
        <translation>处于压摆率限制</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/metrics_table.cpp" line="96"/>
        <source>saturates %1 from %2 s to %3 s (%4 s in all)</source>
        <translation>饱和 %1，从 %2 s 到 %3 s（共 %4 s）</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ModelBox</name>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="18"/>
        <source>Model (DAC codes → sensor counts)</source>
        <translation>模型（DAC 码 → 传感器计数）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="30"/>
        <source>NUM/DEN[:DELAY], coefficients highest power of s first, e.g. -0.024,5.7117e-4/1,0.0277,4.3183e-4 (Enter uses it)</source>
        <translation>NUM/DEN[:DELAY]，系数按 s 的降幂排列，例如 -0.024,5.7117e-4/1,0.0277,4.3183e-4（按 Enter 采用）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="32"/>
        <source>Model as NUM/DEN</source>
        <translation>以 NUM/DEN 表示的模型</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="33"/>
        <source>G(&amp;s)</source>
        <translation>G(&amp;s)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="35"/>
        <source>Active model</source>
        <translation>当前模型</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="36"/>
        <source>The channel&apos;s model chosen on the identification page</source>
        <translation>在辨识页面为该通道选定的模型</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="37"/>
        <source>Eq. (1)</source>
        <translation>式 (1)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="37"/>
        <source>The paper&apos;s identified model, eq. (1)</source>
        <translation>论文辨识得到的模型，式 (1)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="45"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="47"/>
        <source>The sample time the prediction&apos;s discrete PID runs at (the paper&apos;s 10 ms; the virtual PC/104&apos;s servo runs at 1 ms, which changes the figures of eq. (1)&apos;s slow loop by less than 1%)</source>
        <translation>预测中离散 PID 的采样时间（论文为 10 ms；虚拟 PC/104 的伺服以 1 ms 运行，这使式 (1) 慢回路的指标变化不到 1%）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="50"/>
        <source>Sample &amp;time</source>
        <translation>采样时间(&amp;T)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="56"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="58"/>
        <source>The output before the step: with 0-150 V it sets how far the PID can push up and down (the device&apos;s output limits)</source>
        <translation>阶跃前的输出：在 0-150 V 范围内，它决定了 PID 向上和向下能推动多远（设备的输出限幅）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="60"/>
        <source>Rest &amp;output</source>
        <translation>静止输出(&amp;O)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="61"/>
        <source>Run through the PI inverse</source>
        <translation>经由 PI 逆模型运行</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="64"/>
        <source>Apply and the closed-loop step with the controller&apos;s hysteresis inverse on (the PI model of the session&apos;s last up-down sweep; Apply switches it on or off with the design); the model should then come from a step test through it</source>
        <translation>应用和闭环阶跃时打开控制器的迟滞逆模型（会话中最后一次上下扫描的 PI 模型；应用时随设计将其打开或关闭）；此时模型应来自经该逆模型的阶跃测试</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="72"/>
        <source> nm</source>
        <translation> nm</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="73"/>
        <source>The setpoint step predicted and run by &quot;Run closed-loop step&quot;</source>
        <translation>预测并由“运行闭环阶跃”执行的设定值阶跃</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="74"/>
        <source>Ste&amp;p</source>
        <translation>阶跃(&amp;E)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="80"/>
        <source>model: %1</source>
        <translation>模型：%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="82"/>
        <source>model: it must have fewer zeros than poles</source>
        <translation>模型：零点数必须少于极点数</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/model_box.cpp" line="93"/>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2&lt;br&gt;DC gain %3 counts/code</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;：%2&lt;br&gt;直流增益 %3 计数/码</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ModelPlots</name>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="53"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="73"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="76"/>
        <source>time from the record&apos;s start [s]</source>
        <translation>自记录开始的时间 [s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="53"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="73"/>
        <source>y [counts]</source>
        <translation>y [计数]</translation>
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
        <translation>计数</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="54"/>
        <source>Record: input and output</source>
        <translation>记录：输入与输出</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="56"/>
        <source>u [codes]</source>
        <translation>u [码]</translation>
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
        <translation>数据（拖动以选择）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="74"/>
        <source>Measured and model output</source>
        <translation>实测输出与模型输出</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="75"/>
        <source>Model output</source>
        <translation>模型输出</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="76"/>
        <source>y - ŷ [counts]</source>
        <translation>y - ŷ [计数]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="78"/>
        <location filename="../ui/pages/identification/model_plots.cpp" line="79"/>
        <source>Residuals</source>
        <translation>残差</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="80"/>
        <source>real [1/s]</source>
        <translation>实部 [1/s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="80"/>
        <source>imaginary [1/s]</source>
        <translation>虚部 [1/s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="80"/>
        <source>1/s</source>
        <translation>1/s</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="81"/>
        <source>Poles and zeros</source>
        <translation>极点与零点</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="82"/>
        <source>Pole-zero</source>
        <translation>零极点图</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="83"/>
        <source>time [s]</source>
        <translation>时间 [s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="83"/>
        <source>counts per code</source>
        <translation>计数/码</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="83"/>
        <source>counts/code</source>
        <translation>计数/码</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="84"/>
        <source>Step responses of the models</source>
        <translation>各模型的阶跃响应</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="85"/>
        <source>Step</source>
        <translation>阶跃响应</translation>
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
        <translation>频率 [rad/s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="90"/>
        <source>phase [°]</source>
        <translation>相位 [°]</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="90"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="96"/>
        <source>Bode magnitude</source>
        <translation>波特图幅值</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="97"/>
        <source>Bode phase</source>
        <translation>波特图相位</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="98"/>
        <source>Bode</source>
        <translation>波特图</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="144"/>
        <source>measured</source>
        <translation>实测</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="165"/>
        <source>%1 poles</source>
        <translation>%1 个极点</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_plots.cpp" line="168"/>
        <source>%1 zeros</source>
        <translation>%1 个零点</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ModelTableModel</name>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="75"/>
        <source>The estimated initial state&apos;s free response leaves twice the span of the record: it cancels the level, so this gain says nothing about the stack and the model is never recommended (identified with the initial condition &apos;estimate&apos;; &apos;auto&apos; does not keep such a state).</source>
        <translation>估计初始状态的自由响应超出记录跨度的两倍：它抵消了输出电平，因此该增益不反映压电堆的特性，该模型永不被推荐（以初始条件“estimate”辨识；“auto”不会保留这样的状态）。</translation>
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
        <translation>否</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="147"/>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="160"/>
        <source>100 (1 - |y - ŷ| / |y - mean y|) on the estimation record (NRMSE, as MATLAB&apos;s compare); the recommendation uses it</source>
        <translation>100 (1 - |y - ŷ| / |y - ȳ|)，基于估计数据（归一化均方根误差 NRMSE）；推荐依据此值</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="164"/>
        <source>Coefficient of determination R² = 100 (1 - |y - ŷ|² / |y - mean y|²) on the estimation record: the paper&apos;s fitting rate, as far as its numbers show. 1 - R² = (1 - fit)²</source>
        <translation>决定系数 R² = 100 (1 - |y - ŷ|² / |y - ȳ|²)，基于估计数据：就论文的数据所示，即论文的“拟合率”。1 - R² = (1 - 拟合度)²</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="169"/>
        <source>The fit on the second (validation) record</source>
        <translation>在第二段（验证）记录上的拟合度</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="171"/>
        <source>R² on the second (validation) record</source>
        <translation>在第二段（验证）记录上的 R²（决定系数）</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="173"/>
        <source>Mean squared simulation error, counts²</source>
        <translation>均方仿真误差，计数²</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="175"/>
        <source>Akaike&apos;s final prediction error</source>
        <translation>赤池最终预测误差 (FPE)</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="177"/>
        <source>Steady-state gain, counts per DAC code</source>
        <translation>稳态增益，计数/DAC 码</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="183"/>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="184"/>
        <source>Structure</source>
        <translation>结构</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="185"/>
        <source>G(s)</source>
        <translation>G(s)</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="186"/>
        <source>Delay</source>
        <translation>延迟</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="187"/>
        <source>Fit %</source>
        <translation>拟合度 %</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="188"/>
        <source>R² %</source>
        <translation>R² %</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="189"/>
        <source>Valid. fit %</source>
        <translation>验证拟合度 %</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="190"/>
        <source>Valid. R² %</source>
        <translation>验证 R² %</translation>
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
        <translation>稳定</translation>
    </message>
    <message>
        <location filename="../ui/models/model_table_model.cpp" line="196"/>
        <source>DC gain</source>
        <translation>直流增益</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ModelTablePane</name>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="35"/>
        <source>Identified models</source>
        <translation>已辨识的模型</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="69"/>
        <source>Cop&amp;y</source>
        <translation>复制(&amp;Y)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="71"/>
        <source>As text (TABLE I layout)</source>
        <translation>文本格式（表 I 版式）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="72"/>
        <source>As CSV</source>
        <translation>CSV 格式</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="74"/>
        <source>E&amp;xport…</source>
        <translation>导出(&amp;X)…</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="75"/>
        <source>The table as CSV or as JSON in piezoctl identify&apos;s schema</source>
        <translation>以 CSV 或 piezoctl identify 模式的 JSON 导出表格</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="76"/>
        <source>&amp;Use for control</source>
        <translation>用于控制(&amp;U)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="77"/>
        <source>Make the selected (else the recommended) model the channel&apos;s active model and open the tuning page</source>
        <translation>将所选（否则为推荐的）模型设为该通道的当前模型，并打开整定页面</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="99"/>
        <source>&lt;b&gt;Recommended: %1&lt;/b&gt; (fit %2%, R² %3%) — %4</source>
        <translation>&lt;b&gt;推荐：%1&lt;/b&gt;（拟合度 %2%，R² %3%）— %4</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="109"/>
        <source>&lt;b&gt;No recommendation&lt;/b&gt;: %1</source>
        <translation>&lt;b&gt;无推荐&lt;/b&gt;：%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="156"/>
        <source>The table is on the clipboard as CSV</source>
        <translation>表格已作为 CSV 复制到剪贴板</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="157"/>
        <source>The table is on the clipboard as text</source>
        <translation>表格已作为文本复制到剪贴板</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="164"/>
        <source>Export the identification table</source>
        <translation>导出辨识表格</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="165"/>
        <source>JSON (piezoctl identify schema) (*.json);;CSV (*.csv)</source>
        <translation>JSON（piezoctl identify 模式）(*.json);;CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="173"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/model_table_pane.cpp" line="174"/>
        <source>The table was written to %1</source>
        <translation>表格已写入 %1</translation>
    </message>
</context>
<context>
    <name>piezo::ui::OnlineModelPanel</name>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="47"/>
        <source>&lt;b&gt;Online model&lt;/b&gt;: the active structure re-identified on a sliding window of the live record</source>
        <translation>&lt;b&gt;在线模型&lt;/b&gt;：在实时记录的滑动窗口上重新辨识当前结构</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="57"/>
        <source>The structure fitted (the active model&apos;s, when there is one)</source>
        <translation>所拟合的结构（有当前模型时取其结构）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="58"/>
        <source>Device time of data in each fit</source>
        <translation>每次拟合所用数据的设备时间长度</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="59"/>
        <source>Device time between fits</source>
        <translation>两次拟合之间的设备时间</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="60"/>
        <location filename="../ui/widgets/online_model_panel.cpp" line="310"/>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="62"/>
        <source>Structure</source>
        <translation>结构</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="65"/>
        <source>Window</source>
        <translation>窗口</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="67"/>
        <source>Every</source>
        <translation>间隔</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="70"/>
        <source>Staircase</source>
        <translation>阶梯</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="71"/>
        <source>Sine</source>
        <translation>正弦</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="73"/>
        <source>A staircase up and down (DC gain and poles stay identifiable); a sine fixes the response at its frequency only</source>
        <translation>上下阶梯（直流增益和极点均可辨识）；正弦只能确定其频率处的响应</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="81"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="83"/>
        <source>The excitation&apos;s lowest output</source>
        <translation>激励的最低输出</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="84"/>
        <source>The excitation&apos;s highest output</source>
        <translation>激励的最高输出</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="85"/>
        <source>One staircase cycle or one sine period</source>
        <translation>一个阶梯周期或一个正弦周期</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="89"/>
        <source> cycles</source>
        <translation> 个周期</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="90"/>
        <source>Cycles of the excitation</source>
        <translation>激励的周期数</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="91"/>
        <location filename="../ui/widgets/online_model_panel.cpp" line="317"/>
        <source>Excite</source>
        <translation>激励</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="93"/>
        <source>Excitation</source>
        <translation>激励</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="99"/>
        <source>From, to</source>
        <translation>起止</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="104"/>
        <source>Period</source>
        <translation>周期</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="111"/>
        <source>Not running</source>
        <translation>未运行</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="115"/>
        <source>Use this model</source>
        <translation>使用此模型</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="116"/>
        <source>Make the latest fit the channel&apos;s active model and open the tuning page</source>
        <translation>将最新的拟合结果设为该通道的当前模型，并打开整定页面</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="130"/>
        <source>fit, R² [%]</source>
        <translation>拟合度、R² [%]</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="129"/>
        <source>Online model: fit, R² and DC gain over time</source>
        <translation>在线模型：拟合度、R² 和直流增益随时间的变化</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="262"/>
        <source>t = %1 s: fit %2 %, R² %3 %, DC gain %4 counts/code, slowest pole %5%6%7i 1/s</source>
        <translation>t = %1 s：拟合度 %2 %，R² %3 %，直流增益 %4 计数/码，最慢极点 %5%6%7i 1/s</translation>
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
        <translation>直流增益</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="137"/>
        <source>fit %</source>
        <translation>拟合度 %</translation>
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
        <translation>设备时间 [s]</translation>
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
        <translation>在线模型：主导极点随时间的变化</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="144"/>
        <source>Re p</source>
        <translation>Re p</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="169"/>
        <source>%1 (online)</source>
        <translation>%1（在线）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="171"/>
        <source>the live record %1-%2 s</source>
        <translation>实时记录 %1-%2 s</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="182"/>
        <source>window skipped: %1</source>
        <translation>已跳过窗口：%1</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="204"/>
        <source>structure: %1</source>
        <translation>结构：%1</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="225"/>
        <source>following channel %1: the first fit after %2 s of data</source>
        <translation>跟随通道 %1：首次拟合在 %2 s 数据之后</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="234"/>
        <source>stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="253"/>
        <source>The window holds %1 of the active model&apos;s slowest time constant (%2 s); three or more pin its DC gain and poles</source>
        <translation>窗口包含当前模型最慢时间常数（%2 s）的 %1 倍；三倍或以上才能确定其直流增益和极点</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="274"/>
        <source>The window holds %1 of this fit&apos;s slowest time constant: its DC gain is extrapolated past the record; do not use it for control</source>
        <translation>窗口仅包含此拟合最慢时间常数的 %1 倍：其直流增益是在记录之外外推得到的；请勿用于控制</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="279"/>
        <source>This fit&apos;s estimated initial state leaves twice the span of the window&apos;s readings: it cancels the level, so its DC gain says nothing about the stack; do not use it for control</source>
        <translation>此拟合估计的初始状态超出窗口内读数范围的两倍：它抵消了电平，因此其直流增益不反映压电叠堆；请勿用于控制</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="310"/>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <location filename="../ui/widgets/online_model_panel.cpp" line="317"/>
        <source>Stop excitation</source>
        <translation>停止激励</translation>
    </message>
</context>
<context>
    <name>piezo::ui::OutputPanel</name>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="31"/>
        <source>STOP  (all to 0 V)</source>
        <translation>急停（全部归 0 V）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="32"/>
        <source>Emergency stop: every channel to open loop and 0 V at its slew limit (Esc)</source>
        <translation>急停：所有通道切换为开环，并按各自压摆率限制降至 0 V（Esc）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="45"/>
        <location filename="../ui/widgets/output_panel.cpp" line="90"/>
        <source>Output</source>
        <translation>输出</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="51"/>
        <source>Channel</source>
        <translation>通道</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="57"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="59"/>
        <source>0-150 V; the DAC resolves 2.29 mV</source>
        <translation>0-150 V；DAC 分辨率为 2.29 mV</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="60"/>
        <source>Voltage</source>
        <translation>电压</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="62"/>
        <source>Apply</source>
        <translation>应用</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="64"/>
        <source>0 V</source>
        <translation>0 V</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="69"/>
        <source>Live</source>
        <translation>实时</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="89"/>
        <source>Displacement</source>
        <translation>位移</translation>
    </message>
    <message>
        <location filename="../ui/widgets/output_panel.cpp" line="91"/>
        <source>Device time</source>
        <translation>设备时间</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ParameterForm</name>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="28"/>
        <source>updown</source>
        <translation>先升后降</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="29"/>
        <source>up</source>
        <translation>上升</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="30"/>
        <source>down</source>
        <translation>下降</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="31"/>
        <source>step</source>
        <translation>阶跃</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="32"/>
        <source>triangle</source>
        <translation>三角波</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="33"/>
        <source>sine</source>
        <translation>正弦</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="34"/>
        <source>poly</source>
        <translation>多项式</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="35"/>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="36"/>
        <source>pi</source>
        <translation>PI</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="37"/>
        <source>ascending</source>
        <translation>自下而上</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="38"/>
        <source>alternate</source>
        <translation>交替</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="39"/>
        <source>counts</source>
        <translation>计数</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="40"/>
        <source>counts/code</source>
        <translation>计数/码</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="41"/>
        <source>codes/count</source>
        <translation>码/计数</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="42"/>
        <source>codes/(count s)</source>
        <translation>码/(计数·s)</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="43"/>
        <source>codes s/count</source>
        <translation>码·s/计数</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="44"/>
        <source>points</source>
        <translation>个百分点</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="68"/>
        <source>
Range %1 .. %2 %3</source>
        <translation>
范围 %1 .. %2 %3</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="73"/>
        <source>
Default %1 %2</source>
        <translation>
默认值 %1 %2</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="86"/>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="101"/>
        <source>Choose a file</source>
        <translation>选择文件</translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="105"/>
        <source>Model file</source>
        <translation>模型文件</translation>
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
        <translation>重新应用会话中的设计</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="78"/>
        <source>M%1</source>
        <translation>M%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="96"/>
        <source>Top view</source>
        <translation>俯视图</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="107"/>
        <source>Arrow keys jog X/Y in the image frame, Page Up/Down jog Z, Shift ×10, on the selected manipulator; off: the keys do nothing here</source>
        <translation>方向键在图像坐标系中点动 X/Y，Page Up/Down 点动 Z，Shift ×10，作用于所选操纵器；关闭时这些键在此无效</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="111"/>
        <source>Kept by the controller</source>
        <translation>由控制器保存</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="114"/>
        <source>Save to controller</source>
        <translation>保存到控制器</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="115"/>
        <source>*SAV 0: every channel&apos;s design, PI model, velocity, on-target test, limits and coarse drive; recalled at the controller&apos;s start</source>
        <translation>保存到寄存器 0：每个通道的设计、PI 模型、速度、到位检测、限位和粗动驱动；控制器启动时调回</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="117"/>
        <source>Not read yet</source>
        <translation>尚未读取</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="131"/>
        <source>Keyboard jog: ON (arrows, Page Up/Down)</source>
        <translation>键盘点动：开（方向键，Page Up/Down）</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="132"/>
        <source>Keyboard jog: off</source>
        <translation>键盘点动：关</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="146"/>
        <source>Keyboard jog on: the arrow keys and Page Up/Down move M%1</source>
        <translation>键盘点动已开启：方向键和 Page Up/Down 移动 M%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="148"/>
        <source>Keyboard jog off</source>
        <translation>键盘点动已关闭</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="159"/>
        <source>Saved to register 0 at %1: the controller recalls it when it starts</source>
        <translation>已于 %1 保存到寄存器 0：控制器启动时调回</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="162"/>
        <source>The controller saved its settings (*SAV 0)</source>
        <translation>控制器已保存其设置（*SAV 0）</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="163"/>
        <source>The controller did not save its settings: %1</source>
        <translation>控制器未保存其设置：%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="180"/>
        <source>Channel %1: not re-applied: %2</source>
        <translation>通道 %1：未重新应用：%2</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="195"/>
        <source>EMERGENCY STOP: every loop opens and every output ramps to 0 V at its slew limit; the positions above show where each axis is</source>
        <translation>急停：所有回路断开，所有输出按其斜率限制降至 0 V；上方的位置显示各轴所在处</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="258"/>
        <source>Read %1: no channel runs a design</source>
        <translation>读取于 %1：没有通道运行设计</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="260"/>
        <source>Read %1: designs on channels %2</source>
        <translation>读取于 %1：通道 %2 运行设计</translation>
    </message>
    <message>
        <location filename="../ui/pages/position_page.cpp" line="267"/>
        <source>The controller runs no design on channel(s) %1, which this session applied: it started without a saved state. Re-apply them, then Save to controller to keep them.</source>
        <translation>控制器在通道 %1 上没有运行本会话已应用的设计：它启动时没有保存的状态。请重新应用，然后保存到控制器以保留。</translation>
    </message>
</context>
<context>
    <name>piezo::ui::PredictionPlots</name>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="61"/>
        <source>y [counts]</source>
        <translation>y [计数]</translation>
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
        <translation>计数</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="61"/>
        <source>Predicted closed-loop step response</source>
        <translation>预测的闭环阶跃响应</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="64"/>
        <source>time from the step [s]</source>
        <translation>自阶跃起的时间 [s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="65"/>
        <source>u [codes]</source>
        <translation>u [码]</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="65"/>
        <source>codes</source>
        <translation>码</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="64"/>
        <source>Predicted controller output</source>
        <translation>预测的控制器输出</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="70"/>
        <source>setpoint</source>
        <translation>设定值</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="72"/>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="75"/>
        <source>baseline</source>
        <translation>基准</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="73"/>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="76"/>
        <source>predicted</source>
        <translation>预测</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="74"/>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="77"/>
        <source>measured</source>
        <translation>实测</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="103"/>
        <source>Closed-loop step</source>
        <translation>闭环阶跃</translation>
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
        <translation>回路增益</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="109"/>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="138"/>
        <source>frequency [rad/s]</source>
        <translation>频率 [rad/s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="109"/>
        <source>arg L [°]</source>
        <translation>∠L [°]</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="109"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="109"/>
        <source>Loop phase</source>
        <translation>回路相位</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="115"/>
        <source>|L|</source>
        <translation>|L|</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="116"/>
        <source>arg L</source>
        <translation>∠L</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="136"/>
        <source>Loop Bode (GM, PM)</source>
        <translation>回路波特图（幅值裕度、相位裕度）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="138"/>
        <source>|S| [dB]</source>
        <translation>|S| [dB]</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="138"/>
        <source>Sensitivity</source>
        <translation>灵敏度</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="142"/>
        <source>|S|</source>
        <translation>|S|</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="148"/>
        <source>Sensitivity |S| (Ms)</source>
        <translation>灵敏度 |S|（Ms）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="166"/>
        <source>baseline (applied)</source>
        <translation>基准（已应用）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="166"/>
        <source>baseline (paper)</source>
        <translation>基准（论文）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="179"/>
        <source>GM %1 dB</source>
        <translation>幅值裕度 %1 dB</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="182"/>
        <source>PM %1°</source>
        <translation>相位裕度 %1°</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="185"/>
        <source>Ms %1</source>
        <translation>Ms %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="205"/>
        <source>no controller settles before this at this undershoot</source>
        <translation>在此下冲量下，任何控制器都无法在此之前稳定</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/prediction_plots.cpp" line="207"/>
        <source>%1 s at %2 % undershoot (RHP zero %3 rad/s)</source>
        <translation>%1 s，下冲量 %2 %（RHP 零点 %3 rad/s）</translation>
    </message>
</context>
<context>
    <name>piezo::ui::RecordSource</name>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="26"/>
        <source>Data</source>
        <translation>数据</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="32"/>
        <source>A step test or identification run of this session, or an imported CSV file (u in DAC codes, y in sensor counts)</source>
        <translation>本会话中的阶跃测试或辨识运行，或导入的 CSV 文件（u 为 DAC 码，y 为传感器计数）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="34"/>
        <source>Identification data</source>
        <translation>辨识数据</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="35"/>
        <source>&amp;Source</source>
        <translation>数据源(&amp;S)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="37"/>
        <source>&amp;Import CSV…</source>
        <translation>导入 CSV(&amp;I)…</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="37"/>
        <source>Read t, u, y columns from a CSV file (or drop the file here)</source>
        <translation>从 CSV 文件读取 t、u、y 列（或将文件拖放到此处）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="46"/>
        <source>Time column (s)</source>
        <translation>时间列（s）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="47"/>
        <source>Input column (DAC codes)</source>
        <translation>输入列（DAC 码）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="48"/>
        <source>Output column (sensor counts)</source>
        <translation>输出列（传感器计数）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="49"/>
        <source>CSV t, u, y</source>
        <translation>CSV 列 t、u、y</translation>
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
        <translation>取自 t</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="56"/>
        <source>Sample time of a CSV without a time column</source>
        <translation>无时间列的 CSV 的采样时间</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="57"/>
        <source>CSV ts</source>
        <translation>CSV 采样时间</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="68"/>
        <source>Range start</source>
        <translation>范围起点</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="69"/>
        <source>Range end</source>
        <translation>范围终点</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="71"/>
        <source>All</source>
        <translation>全部</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="72"/>
        <source>Fit the whole record</source>
        <translation>拟合整个记录</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="76"/>
        <source>Range from</source>
        <translation>范围从</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="77"/>
        <source>to</source>
        <translation>到</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="80"/>
        <source>Score every model on a second record and recommend by that fit</source>
        <translation>在第二段记录上为每个模型评分，并据此拟合度推荐</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="81"/>
        <source>&amp;Validate on</source>
        <translation>验证数据(&amp;A)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="90"/>
        <source>Import a step record</source>
        <translation>导入阶跃记录</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="90"/>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV 文件 (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="119"/>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="128"/>
        <source>Imported step</source>
        <translation>导入的阶跃</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="131"/>
        <source>%1 run %2 · %3 · %4</source>
        <translation>%1 运行 %2 · %3 · %4</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="129"/>
        <source>Step test</source>
        <translation>阶跃测试</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/record_source.cpp" line="126"/>
        <source>Identification</source>
        <translation>辨识</translation>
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
        <translation>%1：%2 个样本，每 %3 s 一个</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ReferencePathBox</name>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="14"/>
        <source>Reference path (2dof)</source>
        <translation>参考路径 (2dof)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="35"/>
        <source>Setpoint filter Fr(s) = G(s)/K: the PID&apos;s setpoint follows the model&apos;s own response</source>
        <translation>设定值滤波器 Fr(s) = G(s)/K：PID 的设定值沿模型自身的响应变化</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="39"/>
        <source>Feedforward Fu(s) = 1/K, DAC codes per count, added to the PID&apos;s output</source>
        <translation>前馈 Fu(s) = 1/K，单位为 DAC 码/计数，叠加到 PID 的输出上</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="41"/>
        <source>Impulse shaper T:A,... (s, amplitude): the setpoint enters in these parts</source>
        <translation>脉冲整形器 T:A,...（s，幅值）：设定值分这几部分进入</translation>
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
        <translation>整形器</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="47"/>
        <source>Remove path</source>
        <translation>移除路径</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="48"/>
        <source>Predict, apply and run the PID alone</source>
        <translation>仅对 PID 进行预测、应用和运行</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="60"/>
        <source>None: the PID alone follows the setpoint (the 2dof method designs one).</source>
        <translation>无：仅由 PID 跟随设定值（2dof 方法会设计一条参考路径）。</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/pages/tuning/reference_path_box.cpp" line="66"/>
        <source>%n impulse(s) over %1 s, then Fr and Fu; the PID corrects what the model misses.</source>
        <translation>
            <numerusform>%n 个脉冲，历时 %1 s，然后经 Fr 和 Fu；PID 修正模型未覆盖的部分。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>piezo::ui::ResultView</name>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="87"/>
        <source>The run&apos;s result</source>
        <translation>本次运行的结果</translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="92"/>
        <source>The run&apos;s result, second plot</source>
        <translation>本次运行的结果，第二幅图</translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="117"/>
        <source>No result yet.</source>
        <translation>尚无结果。</translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="135"/>
        <source>Warnings: %1</source>
        <translation>警告：%1</translation>
    </message>
</context>
<context>
    <name>piezo::ui::RunsModel</name>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="57"/>
        <source>running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="59"/>
        <source>completed</source>
        <translation>已完成</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="61"/>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="63"/>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="65"/>
        <source>interrupted</source>
        <translation>已中断</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="104"/>
        <source> (crash)</source>
        <translation>（崩溃）</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="111"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="121"/>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="121"/>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="122"/>
        <source>Channel</source>
        <translation>通道</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="122"/>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="123"/>
        <source>Started</source>
        <translation>开始时间</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="123"/>
        <source>Duration (wall)</source>
        <translation>时长（实际）</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="124"/>
        <source>Result</source>
        <translation>结果</translation>
    </message>
</context>
<context>
    <name>piezo::ui::SessionPage</name>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="41"/>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="43"/>
        <location filename="../ui/pages/session_page.cpp" line="49"/>
        <source>all</source>
        <translation>全部</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="47"/>
        <source>Channel</source>
        <translation>通道</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="55"/>
        <source>Use for Verify</source>
        <translation>用于验证</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="55"/>
        <source>Invert this sweep&apos;s fit on the Verify page</source>
        <translation>在“验证”页上对此扫描的拟合求逆</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="57"/>
        <source>Export run…</source>
        <translation>导出运行…</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="58"/>
        <source>The run&apos;s samples as CSV (with a .meta.json sidecar) and the run as JSON</source>
        <translation>将运行的样本导出为 CSV（附 .meta.json 附属文件），并将运行导出为 JSON</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="110"/>
        <source>Session &lt;b&gt;%1&lt;/b&gt; — %2 runs</source>
        <translation>会话 &lt;b&gt;%1&lt;/b&gt; — %2 次运行</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="113"/>
        <source>No session open</source>
        <translation>未打开会话</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="144"/>
        <source>Select a run to see it.</source>
        <translation>选择一次运行以查看。</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="147"/>
        <source>run %1: %2, %3
started %4
device %5
software %6
</source>
        <translation>运行 %1：%2，%3
开始于 %4
设备 %5
软件 %6
</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="153"/>
        <source>message: %1
</source>
        <translation>消息：%1
</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="156"/>
        <source>INTERRUPTED: the program or the machine stopped during this run; its data up to then is kept.
</source>
        <translation>已中断：程序或计算机在此次运行期间停止；已保留截至当时的数据。
</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="158"/>
        <source>
parameters
</source>
        <translation>
参数
</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="162"/>
        <source>No result stored (%1); %2 samples.</source>
        <translation>未保存结果（%1）；%2 个样本。</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="171"/>
        <source>Export run %1</source>
        <translation>导出运行 %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="173"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="179"/>
        <source>exported %1</source>
        <translation>已导出 %1</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="188"/>
        <source>no session is open</source>
        <translation>未打开会话</translation>
    </message>
</context>
<context>
    <name>piezo::ui::StructureBox</name>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="13"/>
        <source>Structures</source>
        <translation>结构</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="17"/>
        <source>The paper&apos;s nine (TABLE I)</source>
        <translation>论文中的九种（表 I）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="18"/>
        <source>All up to 4 poles (20)</source>
        <translation>不超过 4 个极点的全部结构（20 种）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="19"/>
        <source>Custom (tick below)</source>
        <translation>自定义（在下方勾选）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="20"/>
        <source>Structures to fit</source>
        <translation>要拟合的结构</translation>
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
        <translation>%1 个极点，%2 个零点，带延迟</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="42"/>
        <source>%1 poles, %2 zeros</source>
        <translation>%1 个极点，%2 个零点</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="62"/>
        <source> pt</source>
        <translation> 个百分点</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="64"/>
        <source>The simplest stable model whose fit is within this many points of the best is recommended (the paper took 2p1z at 90.35% over 3p2z)</source>
        <translation>在与最佳拟合度相差不超过此百分点数的模型中，推荐最简单的稳定模型（论文在 90.35% 时选取了 2p1z 而非 3p2z）</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="66"/>
        <source>&amp;Margin</source>
        <translation>裕量(&amp;M)</translation>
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
        <translation>表格同时按其排序的信息准则</translation>
    </message>
    <message>
        <location filename="../ui/pages/identification/structure_box.cpp" line="91"/>
        <source>custom structures: tick at least one</source>
        <translation>自定义结构：请至少勾选一个</translation>
    </message>
</context>
<context>
    <name>piezo::ui::TopView</name>
    <message>
        <location filename="../ui/plots/top_view.cpp" line="40"/>
        <source>image x (µm)</source>
        <translation>图像 x (µm)</translation>
    </message>
    <message>
        <location filename="../ui/plots/top_view.cpp" line="40"/>
        <source>image y (µm)</source>
        <translation>图像 y (µm)</translation>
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
        <translation>该通道的 PID 试验</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/trials_view.cpp" line="33"/>
        <source>&amp;Back to this trial</source>
        <translation>回到此试验(&amp;K)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/trials_view.cpp" line="34"/>
        <source>Put the selected trial&apos;s gains in the fields</source>
        <translation>将所选试验的增益填入各字段</translation>
    </message>
</context>
<context>
    <name>piezo::ui::TunePresets</name>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="15"/>
        <source>Automatic tuning</source>
        <translation>自动整定</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="19"/>
        <source>The paper&apos;s gains</source>
        <translation>论文中的增益</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="20"/>
        <source>Phase margin (pm)</source>
        <translation>相位裕度法 (pm)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="21"/>
        <source>Least ITAE (itae)</source>
        <translation>最小 ITAE (itae)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="22"/>
        <source>SIMC PI (simc)</source>
        <translation>SIMC PI (simc)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="23"/>
        <source>Two degrees of freedom (2dof)</source>
        <translation>二自由度 (2dof)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="25"/>
        <source>&amp;Method</source>
        <translation>方法(&amp;M)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="37"/>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="37"/>
        <source>pm: the phase margin to meet</source>
        <translation>pm：要满足的相位裕度</translation>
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
        <translation>itae、2dof：允许的最大超调量</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="41"/>
        <source>pm, itae, 2dof: the largest sensitivity peak allowed (1.0 = the method&apos;s own default: 1.8 for pm, 1.6 for itae and 2dof)</source>
        <translation>pm、itae、2dof：允许的最大灵敏度峰值（1.0 = 方法自身的默认值：pm 为 1.8，itae 和 2dof 为 1.6）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="43"/>
        <source>auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="45"/>
        <source>itae, 2dof: the largest inverse response (the RHP zero&apos;s dip) allowed</source>
        <translation>itae、2dof：允许的最大反向响应（RHP 零点造成的下冲）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="48"/>
        <source>PM ≥</source>
        <translation>PM ≥</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="50"/>
        <source>OS ≤</source>
        <translation>超调 ≤</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="52"/>
        <source>Ms ≤</source>
        <translation>Ms ≤</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="54"/>
        <source>US ≤</source>
        <translation>下冲 ≤</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="57"/>
        <source>&amp;Tune</source>
        <translation>整定(&amp;U)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning/tune_presets.cpp" line="58"/>
        <source>Fill the gains with the method&apos;s design for the model (Ctrl+T)</source>
        <translation>用该方法为模型设计的增益填入各字段（Ctrl+T）</translation>
    </message>
</context>
<context>
    <name>piezo::ui::TuningPage</name>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="35"/>
        <location filename="../ui/pages/tuning_page.cpp" line="120"/>
        <source>the paper&apos;s eq. (1)</source>
        <translation>论文中的式 (1)</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="109"/>
        <source>typed</source>
        <translation>手动输入</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="114"/>
        <source>channel %1 has no active model yet: identify one and press &quot;Use for control&quot;</source>
        <translation>通道 %1 尚无当前模型：请先辨识一个模型并点击“用于控制”</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="175"/>
        <source>the reference path was designed for the previous model: removed (Tune with 2dof designs one for this model)</source>
        <translation>参考路径是为上一个模型设计的：已移除（用 2dof 整定可为此模型重新设计）</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="190"/>
        <source>%1 from %2</source>
        <translation>%1，来自 %2</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="273"/>
        <source>the prediction stops at %1 s (%2 samples of %3 s): a longer sample time shows the whole %4 s</source>
        <translation>预测在 %1 s 处停止（%2 个样本，每个 %3 s）：加长采样时间可显示完整的 %4 s</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="367"/>
        <source>tuning (%1)…</source>
        <translation>正在整定（%1）…</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="373"/>
        <source>%1 found no design: %2</source>
        <translation>%1 未找到设计：%2</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="381"/>
        <source>%1: settling %2 s, overshoot %3%, Ms %4</source>
        <translation>%1：调节时间 %2 s，超调量 %3%，Ms %4</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="127"/>
        <source>tuning failed: %1</source>
        <translation>整定失败：%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="402"/>
        <source>an unstable loop is not applied</source>
        <translation>不稳定的回路不予应用</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="405"/>
        <source>not connected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="420"/>
        <source>applied, through the PI inverse</source>
        <translation>已应用，经 PI 逆模型</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="421"/>
        <source>applied</source>
        <translation>已应用</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="422"/>
        <source>%1; %2</source>
        <translation>%1；%2</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="425"/>
        <source>not applied: %1</source>
        <translation>未应用：%1</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="434"/>
        <source>an unstable loop is not run</source>
        <translation>不稳定的回路不予运行</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="457"/>
        <source>closed-loop step of %1 nm running (%2 s)…</source>
        <translation>%1 nm 的闭环阶跃正在运行（%2 s）…</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="481"/>
        <source>closed-loop step done: settling %1 s measured, %2 s predicted</source>
        <translation>闭环阶跃完成：调节时间实测 %1 s，预测 %2 s</translation>
    </message>
    <message>
        <location filename="../ui/pages/tuning_page.cpp" line="487"/>
        <source>the closed-loop step did not complete: %1</source>
        <translation>闭环阶跃未完成：%1</translation>
    </message>
</context>
</TS>
