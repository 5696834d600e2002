<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>CvCurves</name>
    <message>
        <source>hidden nodes</source>
        <translation>隐含层节点数</translation>
    </message>
    <message>
        <source>normalised CV MSE</source>
        <translation>归一化交叉验证 MSE</translation>
    </message>
    <message>
        <source>Stage 2: normalised CV MSE over node pairs (log10)</source>
        <translation>第 2 级：各节点数组合的归一化交叉验证 MSE（log10）</translation>
    </message>
    <message>
        <source>nodes, second hidden layer</source>
        <translation>节点数，第二隐含层</translation>
    </message>
    <message>
        <source>nodes, first hidden layer</source>
        <translation>节点数，第一隐含层</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>%1: %2 %3 (target at most %4 %3)</source>
        <translation>%1：%2 %3（目标不超过 %4 %3）</translation>
    </message>
    <message>
        <source>%1: %2 %3 (set %4 ± %5 %3)</source>
        <translation>%1：%2 %3（设定值 %4 ± %5 %3）</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation>%1 小时 %2 分钟</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 分 %2 秒</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
</context>
<context>
    <name>hydrocast::report::Certificate</name>
    <message>
        <source>pass</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>outside the limit</source>
        <translation>超出限值</translation>
    </message>
    <message>
        <source>not run</source>
        <translation>未进行</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>crawling: the speed varies by more than the limit</source>
        <translation>爬行：速度波动超过限值</translation>
    </message>
    <message>
        <source>not run: the plan stopped before this step</source>
        <translation>未进行：试验计划在此步骤之前停止</translation>
    </message>
    <message>
        <source>stopped by the pressure alarm</source>
        <translation>因压力报警停止</translation>
    </message>
    <message>
        <source>speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>cap-side pressure</source>
        <translation>无杆腔压力</translation>
    </message>
    <message>
        <source>rod-side pressure</source>
        <translation>有杆腔压力</translation>
    </message>
    <message>
        <source>time to first movement</source>
        <translation>开始运动前的时间</translation>
    </message>
    <message>
        <source>pressure in the other chamber</source>
        <translation>另一腔压力</translation>
    </message>
    <message>
        <source>net starting pressure</source>
        <translation>净启动压力</translation>
    </message>
    <message>
        <source>breakaway force</source>
        <translation>启动力</translation>
    </message>
    <message>
        <source>mean pressure during the hold</source>
        <translation>保压期间平均压力</translation>
    </message>
    <message>
        <source>pressure drop during the hold</source>
        <translation>保压期间压降</translation>
    </message>
    <message>
        <source>movement during the hold</source>
        <translation>保压期间位移</translation>
    </message>
    <message>
        <source>proof pressure</source>
        <translation>试验压力</translation>
    </message>
    <message>
        <source>hold time</source>
        <translation>保压时间</translation>
    </message>
    <message>
        <source>external leakage</source>
        <translation>外泄漏</translation>
    </message>
    <message>
        <source>leakage</source>
        <translation>泄漏量</translation>
    </message>
    <message>
        <source>pressure difference</source>
        <translation>压差</translation>
    </message>
    <message>
        <source>leakage coefficient</source>
        <translation>泄漏系数</translation>
    </message>
    <message>
        <source>evaluated over</source>
        <translation>评估时长</translation>
    </message>
    <message>
        <source>creep speed</source>
        <translation>蠕动速度</translation>
    </message>
    <message>
        <source>mean speed</source>
        <translation>平均速度</translation>
    </message>
    <message>
        <source>speed variation (CV)</source>
        <translation>速度波动（变异系数）</translation>
    </message>
    <message>
        <source>extended end</source>
        <translation>伸出端</translation>
    </message>
    <message>
        <source>retracted end</source>
        <translation>缩回端</translation>
    </message>
    <message>
        <source>pressure decay</source>
        <translation>压降法</translation>
    </message>
    <message>
        <source>settle (creep under load)</source>
        <translation>沉降法（负载下蠕动）</translation>
    </message>
    <message>
        <source>extension</source>
        <translation>伸出</translation>
    </message>
    <message>
        <source>retraction</source>
        <translation>缩回</translation>
    </message>
    <message>
        <source>at %1 MPa</source>
        <translation>%1 MPa 时</translation>
    </message>
    <message>
        <source>time</source>
        <translation>时间</translation>
    </message>
    <message>
        <source>displacement</source>
        <translation>位移</translation>
    </message>
    <message>
        <source>Trial run</source>
        <translation>试运行</translation>
    </message>
    <message>
        <source>Minimum starting pressure, extending</source>
        <translation>最低启动压力（伸出）</translation>
    </message>
    <message>
        <source>Minimum starting pressure, retracting</source>
        <translation>最低启动压力（缩回）</translation>
    </message>
    <message>
        <source>Proof pressure</source>
        <translation>耐压试验</translation>
    </message>
    <message>
        <source>Internal leakage</source>
        <translation>内泄漏</translation>
    </message>
    <message>
        <source>Low-pressure run (crawling)</source>
        <translation>低压运行（爬行）</translation>
    </message>
    <message>
        <source>Load efficiency</source>
        <translation>负载效率</translation>
    </message>
    <message>
        <source>Stroke</source>
        <translation>行程</translation>
    </message>
    <message>
        <source>Test certificate</source>
        <translation>试验合格证</translation>
    </message>
    <message>
        <source>Cylinder serial number</source>
        <translation>液压缸序列号</translation>
    </message>
    <message>
        <source>Cylinder type</source>
        <translation>液压缸型号</translation>
    </message>
    <message>
        <source>Rated pressure</source>
        <translation>额定压力</translation>
    </message>
    <message>
        <source>Test rig</source>
        <translation>试验台</translation>
    </message>
    <message>
        <source>Oil</source>
        <translation>油液</translation>
    </message>
    <message>
        <source>Oil temperature</source>
        <translation>油温</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>试验员</translation>
    </message>
    <message>
        <source>Date of test</source>
        <translation>试验日期</translation>
    </message>
    <message>
        <source>Test plan</source>
        <translation>试验计划</translation>
    </message>
    <message>
        <source>Overall verdict</source>
        <translation>总结论</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Each step&apos;s measured value against the plan&apos;s limit.</source>
        <translation>各步骤测量值与试验计划限值的比较。</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>步骤</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>测量值</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>限值</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>结论</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>Value %1, limit %2: %3.</source>
        <translation>测量值 %1，限值 %2：%3。</translation>
    </message>
    <message>
        <source>Figures of the step.</source>
        <translation>本步骤的数据。</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>项目</translation>
    </message>
    <message>
        <source>Operator&apos;s entries</source>
        <translation>试验员记录</translation>
    </message>
    <message>
        <source>Question</source>
        <translation>问题</translation>
    </message>
    <message>
        <source>Answer</source>
        <translation>回答</translation>
    </message>
    <message>
        <source>Signature</source>
        <translation>签字</translation>
    </message>
    <message>
        <source>Tested by: %1          Signature: ____________________          Date: %2</source>
        <translation>试验员：%1          签字：____________________          日期：%2</translation>
    </message>
</context>
<context>
    <name>hydrocast::report::Writer</name>
    <message>
        <source>page %1 of %2</source>
        <translation>第 %1 页，共 %2 页</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::AcceptanceDialog</name>
    <message>
        <source>Acceptance test</source>
        <translation>出厂试验</translation>
    </message>
    <message>
        <source>e.g. HC-50-0001</source>
        <translation>例如 HC-50-0001</translation>
    </message>
    <message>
        <source>Plan file…</source>
        <translation>试验计划文件…</translation>
    </message>
    <message>
        <source>Cylinder serial number</source>
        <translation>液压缸序列号</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>试验员</translation>
    </message>
    <message>
        <source>Test plan</source>
        <translation>试验计划</translation>
    </message>
    <message>
        <source>Rig</source>
        <translation>试验台</translation>
    </message>
    <message>
        <source>Campaign file</source>
        <translation>试验数据文件</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>步骤</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>测量值</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>限值</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>The operator</source>
        <translation>试验员</translation>
    </message>
    <message>
        <source>Confirm</source>
        <translation>确认</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <source>Certificate…</source>
        <translation>试验合格证…</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>Acceptance plan</source>
        <translation>出厂试验计划</translation>
    </message>
    <message>
        <source>Plans (*.json)</source>
        <translation>试验计划 (*.json)</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <source>Test certificate</source>
        <translation>试验合格证</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation>PDF (*.pdf);;HTML (*.html)</translation>
    </message>
    <message>
        <source>running</source>
        <translation>进行中</translation>
    </message>
    <message>
        <source>done</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>waiting</source>
        <translation>等待中</translation>
    </message>
    <message>
        <source>Enter the cylinder&apos;s serial number.</source>
        <translation>请输入液压缸序列号。</translation>
    </message>
    <message>
        <source>not run</source>
        <translation>未进行</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>The cylinder passed.</source>
        <translation>液压缸试验合格。</translation>
    </message>
    <message>
        <source>The cylinder FAILED.</source>
        <translation>液压缸试验不合格。</translation>
    </message>
    <message>
        <source>Campaign: %1</source>
        <translation>试验数据：%1</translation>
    </message>
    <message>
        <source>Cannot write the certificate: %1</source>
        <translation>无法写入试验合格证：%1</translation>
    </message>
    <message>
        <source>Certificate written: %1</source>
        <translation>试验合格证已写入：%1</translation>
    </message>
    <message>
        <source>Resume interrupted run</source>
        <translation>继续中断的试验</translation>
    </message>
    <message>
        <source>An interrupted run of cylinder %1 is in this campaign&apos;s file (%2 of %3 steps finished): Resume continues it, Start begins afresh.</source>
        <translation>该试验数据文件中有液压缸 %1 的一次中断试验（已完成 %2/%3 个步骤）：“继续”将接着进行，“开始”将重新开始。</translation>
    </message>
    <message>
        <source>Run on</source>
        <translation>运行于</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::AcceptanceRunner</name>
    <message>
        <source>An acceptance run is running already.</source>
        <translation>已有出厂试验正在进行。</translation>
    </message>
    <message>
        <source>The plan cannot run on this rig: %1</source>
        <translation>该试验计划无法在此试验台上执行：%1</translation>
    </message>
    <message>
        <source>Choose a new campaign file (this one exists): %1</source>
        <translation>请选择新的试验数据文件（该文件已存在）：%1</translation>
    </message>
    <message>
        <source>Serial line %1, %2 Bd</source>
        <translation>串行线路 %1，%2 Bd</translation>
    </message>
    <message>
        <source>Modbus RTU %1</source>
        <translation>Modbus RTU %1</translation>
    </message>
    <message>
        <source>Simulated rig (in process)</source>
        <translation>仿真试验台（进程内）</translation>
    </message>
    <message>
        <source>Choose the serial port of the rig.</source>
        <translation>请选择试验台的串口。</translation>
    </message>
    <message>
        <source>%1 (%2). The steps finished are kept; Resume continues the run.</source>
        <translation>%1（%2）。已完成的步骤已保留；“继续”可接着运行。</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::ChartView</name>
    <message>
        <source>Cannot write %1</source>
        <translation>无法写入 %1</translation>
    </message>
    <message>
        <source>Save as .png or .svg: %1</source>
        <translation>请保存为 .png 或 .svg：%1</translation>
    </message>
    <message>
        <source>Copy chart</source>
        <translation>复制图表</translation>
    </message>
    <message>
        <source>Save chart</source>
        <translation>保存图表</translation>
    </message>
    <message>
        <source>Save as PNG…</source>
        <translation>另存为 PNG…</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>Save as SVG…</source>
        <translation>另存为 SVG…</translation>
    </message>
    <message>
        <source>SVG drawing (*.svg)</source>
        <translation>SVG 图形 (*.svg)</translation>
    </message>
    <message>
        <source>Reset zoom (Home)</source>
        <translation>重置缩放（Home）</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::ChecklistPage</name>
    <message>
        <source>Tick every item when it is done on the rig.</source>
        <translation>在试验台上完成每一项后将其勾选。</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::EventLogModel</name>
    <message>
        <source>Device time (s)</source>
        <translation>设备时间 (s)</translation>
    </message>
    <message>
        <source>Time (UTC)</source>
        <translation>时间 (UTC)</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>消息</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::ExperimentRun</name>
    <message>
        <source>run resumed at condition %1 of %2</source>
        <translation>运行从第 %1 个工况（共 %2 个）继续</translation>
    </message>
    <message>
        <source>run started: %1 conditions</source>
        <translation>运行开始：共 %1 个工况</translation>
    </message>
    <message>
        <source>operator confirmed: %1</source>
        <translation>操作员已确认：%1</translation>
    </message>
    <message>
        <source>Ready to run the test matrix.</source>
        <translation>准备运行试验矩阵。</translation>
    </message>
    <message>
        <source>The test matrix is done.</source>
        <translation>试验矩阵已完成。</translation>
    </message>
    <message>
        <source>Paused: %1</source>
        <translation>已暂停：%1</translation>
    </message>
    <message>
        <source>Set relief valve 25 to %1 MPa, extend load cylinder 16 against rod 12 (valve 17) and retract cylinder 12 (valve 7).</source>
        <translation>将溢流阀 25 调至 %1 MPa，使加载缸 16 顶住缸 12 的活塞杆伸出（阀 17），并使缸 12 缩回（阀 7）。</translation>
    </message>
    <message>
        <source>Centre valves 7 and 17; close throttle valve 9 and set speed-control valve 8 to %1 L/min.</source>
        <translation>阀 7 和阀 17 回中位；关闭节流阀 9，将调速阀 8 调至 %1 L/min。</translation>
    </message>
    <message>
        <source>Centre valves 7 and 17; set throttle valve 9 to %1 L/min (valve 8 open).</source>
        <translation>阀 7 和阀 17 回中位；将节流阀 9 调至 %1 L/min（阀 8 全开）。</translation>
    </message>
    <message>
        <source>Hold the oil at %1 °C (heater) and wait until the temperature is in tolerance.</source>
        <translation>将油温保持在 %1 °C（加热器），等待温度进入允差范围。</translation>
    </message>
    <message>
        <source>Extend cylinder 12 through directional valve 7; the stroke is being recorded.</source>
        <translation>通过换向阀 7 使缸 12 伸出；正在记录该行程。</translation>
    </message>
    <message>
        <source>condition %1: relief valve 25 set to %2 MPa, heater to %3 °C</source>
        <translation>工况 %1：溢流阀 25 设为 %2 MPa，加热器设为 %3 °C</translation>
    </message>
    <message>
        <source>valve 17 extend load cylinder, valve 7 retract cylinder 12</source>
        <translation>阀 17 使加载缸伸出，阀 7 使缸 12 缩回</translation>
    </message>
    <message>
        <source>run finished: %1 strokes</source>
        <translation>运行结束：共 %1 个行程</translation>
    </message>
    <message>
        <source>aborted: %1</source>
        <translation>已中止：%1</translation>
    </message>
    <message>
        <source>run paused: %1</source>
        <translation>运行已暂停：%1</translation>
    </message>
    <message>
        <source>run resumed</source>
        <translation>运行已继续</translation>
    </message>
    <message>
        <source>superseded</source>
        <translation>已被取代</translation>
    </message>
    <message>
        <source>stroke %1 (condition %2) to be redone</source>
        <translation>行程 %1（工况 %2）待重做</translation>
    </message>
    <message>
        <source>aborted: redone at the operator&apos;s request</source>
        <translation>已中止：应操作员要求重做</translation>
    </message>
    <message>
        <source>condition restarted at the operator&apos;s request</source>
        <translation>应操作员要求重新开始该工况</translation>
    </message>
    <message>
        <source>aborted: skipped at the operator&apos;s request</source>
        <translation>已中止：应操作员要求跳过</translation>
    </message>
    <message>
        <source>condition %1 skipped</source>
        <translation>工况 %1 已跳过</translation>
    </message>
    <message>
        <source>link lost: %1</source>
        <translation>连接丢失：%1</translation>
    </message>
    <message>
        <source>the link to the DAQ was lost (%1)</source>
        <translation>与数据采集器的连接丢失（%1）</translation>
    </message>
    <message>
        <source>link restored</source>
        <translation>连接已恢复</translation>
    </message>
    <message>
        <source>emergency stop (%1)</source>
        <translation>急停（%1）</translation>
    </message>
    <message>
        <source>Displacement x</source>
        <translation>位移 x</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Oil temperature T</source>
        <translation>油温 T</translation>
    </message>
    <message>
        <source>°C</source>
        <translation>°C</translation>
    </message>
    <message>
        <source>Inlet flow Qs</source>
        <translation>进口流量 Qs</translation>
    </message>
    <message>
        <source>L/min</source>
        <translation>L/min</translation>
    </message>
    <message>
        <source>cylinder 12 did not reach the retracted end in 20 s</source>
        <translation>缸 12 未在 20 s 内到达缩回终点</translation>
    </message>
    <message>
        <source>speed-control valve 8 set to %1 L/min</source>
        <translation>调速阀 8 设为 %1 L/min</translation>
    </message>
    <message>
        <source>throttle valve 9 set to %1 L/min</source>
        <translation>节流阀 9 设为 %1 L/min</translation>
    </message>
    <message>
        <source>directional valve 7 to extend</source>
        <translation>换向阀 7 切换到伸出</translation>
    </message>
    <message>
        <source>directional valve 7 to centre</source>
        <translation>换向阀 7 回中位</translation>
    </message>
    <message>
        <source>Stroke %1 (condition %2): complete, %3 samples</source>
        <translation>行程 %1（工况 %2）：完整，%3 个采样点</translation>
    </message>
    <message>
        <source>Stroke %1 (condition %2): rejected, %3</source>
        <translation>行程 %1（工况 %2）：已剔除，%3</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::ExperimentWizard</name>
    <message>
        <source>Experiment – %1</source>
        <translation>试验 – %1</translation>
    </message>
    <message>
        <source>Step 1: components</source>
        <translation>步骤 1：元件</translation>
    </message>
    <message>
        <source>Components and connectors checked</source>
        <translation>元件和接头已检查</translation>
    </message>
    <message>
        <source>Valves 8 and 9 open</source>
        <translation>阀 8 和阀 9 已打开</translation>
    </message>
    <message>
        <source>Cylinder 12 retracted</source>
        <translation>缸 12 已缩回</translation>
    </message>
    <message>
        <source>Step 2: filling</source>
        <translation>步骤 2：充油</translation>
    </message>
    <message>
        <source>Both relief valves released, pump 3 started</source>
        <translation>两个溢流阀均已卸荷，泵 3 已启动</translation>
    </message>
    <message>
        <source>Relief valves 23 and 25 set to 12 MPa</source>
        <translation>溢流阀 23 和 25 已调至 12 MPa</translation>
    </message>
    <message>
        <source>Both cylinders extended and retracted several times (filled)</source>
        <translation>两缸已多次伸缩（已充满油）</translation>
    </message>
    <message>
        <source>Step 3: sensors and DAQ</source>
        <translation>步骤 3：传感器和数据采集</translation>
    </message>
    <message>
        <source>Sensors powered, DAQ connected</source>
        <translation>传感器已上电，数据采集器已连接</translation>
    </message>
    <message>
        <source>Relief valve 23 at 12 MPa</source>
        <translation>溢流阀 23 处于 12 MPa</translation>
    </message>
    <message>
        <source>Every sensor answers (see the live view)</source>
        <translation>每个传感器均有响应（见实时视图）</translation>
    </message>
    <message>
        <source>the experiment wizard was closed</source>
        <translation>试验向导已关闭</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::Help</name>
    <message>
        <source>the desktop app, serial and Modbus acquisition, reports</source>
        <translation>桌面应用、串口与 Modbus 数据采集、报告</translation>
    </message>
    <message>
        <source>the rig twin&apos;s stiff solver</source>
        <translation>试验台数字孪生的刚性求解器</translation>
    </message>
    <message>
        <source>networks, trainers, least squares</source>
        <translation>神经网络、训练器、最小二乘</translation>
    </message>
    <message>
        <source>the campaign store</source>
        <translation>试验数据存储</translation>
    </message>
    <message>
        <source>rig, protocol, plan and model files</source>
        <translation>试验台、规程、试验计划和模型文件</translation>
    </message>
    <message>
        <source>Predicts a hydraulic cylinder&apos;s displacement one horizon ahead from five rig sensors, and runs the cylinder&apos;s acceptance tests.</source>
        <translation>根据试验台的五个传感器预测液压缸在一个预测时域后的位移，并进行液压缸出厂试验。</translation>
    </message>
    <message>
        <source>Licence: GNU General Public License, version 3 or later (GPL-3.0-or-later).</source>
        <translation>许可证：GNU 通用公共许可证第 3 版或更高版本（GPL-3.0-or-later）。</translation>
    </message>
    <message>
        <source>Build: %1. Running on Qt %2.</source>
        <translation>构建：%1。运行于 Qt %2。</translation>
    </message>
    <message>
        <source>Library</source>
        <translation>库</translation>
    </message>
    <message>
        <source>used for</source>
        <translation>用途</translation>
    </message>
    <message>
        <source>licence</source>
        <translation>许可证</translation>
    </message>
    <message>
        <source>the analysis charts (zoom, pan, crosshair)</source>
        <translation>分析图表（缩放、平移、十字光标）</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>滚轮</translation>
    </message>
    <message>
        <source>Chart: zoom about the cursor (in Results: click the chart first, or hold Ctrl)</source>
        <translation>图表：以光标为中心缩放（在结果页中：先单击图表，或按住 Ctrl）</translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation>左键拖动</translation>
    </message>
    <message>
        <source>Chart: zoom to the rectangle</source>
        <translation>图表：缩放到矩形区域</translation>
    </message>
    <message>
        <source>Middle drag, Ctrl+left drag, arrow keys</source>
        <translation>中键拖动、Ctrl+左键拖动、方向键</translation>
    </message>
    <message>
        <source>Chart: pan</source>
        <translation>图表：平移</translation>
    </message>
    <message>
        <source>Double click, Home</source>
        <translation>双击、Home</translation>
    </message>
    <message>
        <source>Chart: back to the whole chart</source>
        <translation>图表：回到完整图表</translation>
    </message>
    <message>
        <source>Click on a legend entry</source>
        <translation>单击图例项</translation>
    </message>
    <message>
        <source>Chart: hide or show the series</source>
        <translation>图表：隐藏或显示该数据系列</translation>
    </message>
    <message>
        <source>Right click</source>
        <translation>右键单击</translation>
    </message>
    <message>
        <source>Chart: copy, save as PNG or SVG</source>
        <translation>图表：复制，另存为 PNG 或 SVG</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::ImportDialog</name>
    <message>
        <source>— not imported</source>
        <translation>— 不导入</translation>
    </message>
    <message>
        <source>time t</source>
        <translation>时间 t</translation>
    </message>
    <message>
        <source>cap-side pressure pn</source>
        <translation>无杆腔压力 pn</translation>
    </message>
    <message>
        <source>rod-side pressure pr</source>
        <translation>有杆腔压力 pr</translation>
    </message>
    <message>
        <source>inlet flow qs</source>
        <translation>进口流量 qs</translation>
    </message>
    <message>
        <source>oil temperature T</source>
        <translation>油温 T</translation>
    </message>
    <message>
        <source>displacement x</source>
        <translation>位移 x</translation>
    </message>
    <message>
        <source>stroke id</source>
        <translation>行程编号</translation>
    </message>
    <message>
        <source>load set point</source>
        <translation>负载设定值</translation>
    </message>
    <message>
        <source>flow set point</source>
        <translation>流量设定值</translation>
    </message>
    <message>
        <source>temperature set point</source>
        <translation>温度设定值</translation>
    </message>
    <message>
        <source>stroke phase</source>
        <translation>行程阶段</translation>
    </message>
    <message>
        <source>disturbance scenario</source>
        <translation>扰动场景</translation>
    </message>
    <message>
        <source>DAQ sequence number</source>
        <translation>DAQ 序号</translation>
    </message>
    <message>
        <source>from the file / not given</source>
        <translation>来自文件 / 未给出</translation>
    </message>
    <message>
        <source>Import data</source>
        <translation>导入数据</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>文件：</translation>
    </message>
    <message>
        <source>Into campaign:</source>
        <translation>导入到试验：</translation>
    </message>
    <message>
        <source>A campaign that does not exist yet is created</source>
        <translation>尚不存在的试验将被创建</translation>
    </message>
    <message>
        <source>comma ,</source>
        <translation>逗号 ,</translation>
    </message>
    <message>
        <source>semicolon ;</source>
        <translation>分号 ;</translation>
    </message>
    <message>
        <source>tab</source>
        <translation>制表符</translation>
    </message>
    <message>
        <source>point 1.5</source>
        <translation>小数点 1.5</translation>
    </message>
    <message>
        <source>comma 1,5</source>
        <translation>小数逗号 1,5</translation>
    </message>
    <message>
        <source>The line the column names are on; the lines before it are skipped</source>
        <translation>列名所在的行；之前的行被跳过</translation>
    </message>
    <message>
        <source>profile name</source>
        <translation>配置名称</translation>
    </message>
    <message>
        <source>Save profile</source>
        <translation>保存配置</translation>
    </message>
    <message>
        <source>Delimiter:</source>
        <translation>分隔符：</translation>
    </message>
    <message>
        <source>Decimal:</source>
        <translation>小数符号：</translation>
    </message>
    <message>
        <source>Header line:</source>
        <translation>表头行：</translation>
    </message>
    <message>
        <source>Profile:</source>
        <translation>配置：</translation>
    </message>
    <message>
        <source>Profile “%1” saved in %2</source>
        <translation>配置“%1”已保存到 %2</translation>
    </message>
    <message>
        <source>First rows of the file</source>
        <translation>文件的前几行</translation>
    </message>
    <message>
        <source>File column</source>
        <translation>文件列</translation>
    </message>
    <message>
        <source>HydroCast channel</source>
        <translation>HydroCast 通道</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>增益</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>偏移</translation>
    </message>
    <message>
        <source>Columns: value = raw × gain + offset, in the unit chosen</source>
        <translation>列：值 = 原始值 × 增益 + 偏移，以所选单位计</translation>
    </message>
    <message>
        <source>from the time column</source>
        <translation>来自时间列</translation>
    </message>
    <message>
        <source>from the sample index</source>
        <translation>来自采样序号</translation>
    </message>
    <message>
        <source>Time:</source>
        <translation>时间：</translation>
    </message>
    <message>
        <source>one stroke, or by the stroke id column</source>
        <translation>一个行程，或按行程编号列</translation>
    </message>
    <message>
        <source>detected from the displacement</source>
        <translation>由位移检测</translation>
    </message>
    <message>
        <source>Strokes:</source>
        <translation>行程：</translation>
    </message>
    <message>
        <source>load</source>
        <translation>负载</translation>
    </message>
    <message>
        <source>flow</source>
        <translation>流量</translation>
    </message>
    <message>
        <source>temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <source>Set points:</source>
        <translation>设定值：</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>导入</translation>
    </message>
    <message>
        <source>Into campaign</source>
        <translation>导入到试验</translation>
    </message>
    <message>
        <source>HydroCast campaigns (*.hcdb)</source>
        <translation>HydroCast 试验 (*.hcdb)</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>无法读取 %1：%2</translation>
    </message>
    <message>
        <source>The file has the header of profile “%1”: its mapping is filled in.</source>
        <translation>文件表头与配置“%1”相同：已填入其映射。</translation>
    </message>
    <message>
        <source>Guessed from the first lines: check the delimiter, decimal separator and header line, then map the columns.</source>
        <translation>根据前几行推测：请检查分隔符、小数符号和表头行，然后映射各列。</translation>
    </message>
    <message>
        <source>Two-point…</source>
        <translation>两点…</translation>
    </message>
    <message>
        <source>Gain and offset from two readings: raw A is value A, raw B is value B</source>
        <translation>由两个读数求增益和偏移：原始值 A 对应值 A，原始值 B 对应值 B</translation>
    </message>
    <message>
        <source>Two-point calibration of %1</source>
        <translation>%1 的两点标定</translation>
    </message>
    <message>
        <source>raw A</source>
        <translation>原始值 A</translation>
    </message>
    <message>
        <source>value A</source>
        <translation>值 A</translation>
    </message>
    <message>
        <source>raw B</source>
        <translation>原始值 B</translation>
    </message>
    <message>
        <source>value B</source>
        <translation>值 B</translation>
    </message>
    <message>
        <source>Two-point calibration: give four numbers, with two different raw values.</source>
        <translation>两点标定：请给出四个数，两个原始值须不同。</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <source>Give the profile a name.</source>
        <translation>请为配置命名。</translation>
    </message>
    <message>
        <source>Cannot make the folder %1</source>
        <translation>无法创建文件夹 %1</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>Choose the file to import and the campaign to import into.</source>
        <translation>请选择要导入的文件和目标试验。</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Importing %1…</source>
        <translation>正在导入 %1…</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>Imported %1 rows: %2 strokes, %3 samples of no stroke, into %4%5.</source>
        <translation>已导入 %1 行：%2 个行程，%3 个不属于行程的采样，导入到 %4%5。</translation>
    </message>
    <message>
        <source> (created)</source>
        <translation>（已创建）</translation>
    </message>
    <message>
        <source>Not imported: %1.</source>
        <translation>未导入：%1。</translation>
    </message>
    <message>
        <source>Import cancelled: nothing was stored.</source>
        <translation>导入已取消：未保存任何内容。</translation>
    </message>
    <message>
        <source>Nothing imported: %1</source>
        <translation>未导入任何内容：%1</translation>
    </message>
    <message>
        <source>Logs (*.csv *.txt *.tsv *.dat *.lvm);;All files (*)</source>
        <translation>记录文件 (*.csv *.txt *.tsv *.dat *.lvm);;所有文件 (*)</translation>
    </message>
    <message>
        <source>A LabVIEW measurement file: its header gives the delimiter, the decimal separator and the column names; later segments are read on. Map the columns.</source>
        <translation>LabVIEW 测量文件：其文件头给出分隔符、小数符号和列名；后续数据段一并读取。请映射各列。</translation>
    </message>
    <message>
        <source>The file has no flow column: the inlet flow is stored as missing (NaN). To train on it, choose the theoretical stage-1 target (the flow from the displacement, eq. 20) and the cascade&apos;s inputs for the single network; the eq. 17 and physics-oracle baselines need the measured flow and are left out.</source>
        <translation>文件没有流量列：进口流量按缺失值（NaN）保存。若要在其上训练，请选择第一级的理论目标（由位移求得的流量，式 20），并让单一网络使用级联网络的输入；式 17 基线和物理基线需要实测流量，将被略去。</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::IoSource</name>
    <message>
        <source>Serial %1, %2 Bd</source>
        <translation>串口 %1，%2 Bd</translation>
    </message>
    <message>
        <source>Modbus RTU %1, %2 Bd, unit %3</source>
        <translation>Modbus RTU %1，%2 Bd，从站 %3</translation>
    </message>
    <message>
        <source>Modbus TCP %1:%2</source>
        <translation>Modbus TCP 设备 %1:%2</translation>
    </message>
    <message>
        <source>Text stream %1, %2 Bd</source>
        <translation>文本流 %1，%2 Bd</translation>
    </message>
    <message>
        <source>Simulated rig (%1, %2 Hz, %3x)</source>
        <translation>仿真试验台（%1，%2 Hz，%3 倍速）</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::LiveView</name>
    <message>
        <source>pn cap-side pressure</source>
        <translation>pn 无杆腔压力</translation>
    </message>
    <message>
        <source>pr rod-side pressure</source>
        <translation>pr 有杆腔压力</translation>
    </message>
    <message>
        <source>Qs inlet flow</source>
        <translation>Qs 进口流量</translation>
    </message>
    <message>
        <source>T oil temperature</source>
        <translation>T 油温</translation>
    </message>
    <message>
        <source>x displacement</source>
        <translation>x 位移</translation>
    </message>
    <message>
        <source>Readings</source>
        <translation>读数</translation>
    </message>
    <message>
        <source>Cap-side pressure pn</source>
        <translation>无杆腔压力 pn</translation>
    </message>
    <message>
        <source>Rod-side pressure pr</source>
        <translation>有杆腔压力 pr</translation>
    </message>
    <message>
        <source>Inlet flow Qs</source>
        <translation>进口流量 Qs</translation>
    </message>
    <message>
        <source>Oil temperature T</source>
        <translation>油温 T</translation>
    </message>
    <message>
        <source>Displacement x</source>
        <translation>位移 x</translation>
    </message>
    <message>
        <source>x predicted one horizon ahead</source>
        <translation>x 提前一个时域的预测值</translation>
    </message>
    <message>
        <source>No model loaded</source>
        <translation>未加载模型</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>目标</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>No model loaded: no prediction.</source>
        <translation>未加载模型：无预测。</translation>
    </message>
    <message>
        <source>Prediction +%1 ms: %2; inputs inside the training envelope</source>
        <translation>预测 +%1 ms：%2；输入在训练范围内</translation>
    </message>
    <message>
        <source>Prediction +%1 ms: %2; outside the training envelope: %3</source>
        <translation>预测 +%1 ms：%2；超出训练范围：%3</translation>
    </message>
    <message>
        <source>CLOSE NOW</source>
        <translation>立即关阀</translation>
    </message>
    <message>
        <source>Delay map…</source>
        <translation>延迟映射…</translation>
    </message>
    <message>
        <source>Load the stopping-delay map of hydrocast-cli position --json: the indicator then scales the model&apos;s predicted travel to the delay of the present pressure, flow and temperature</source>
        <translation>加载 hydrocast-cli position --json 的停止延迟映射：指示器随后按当前压力、流量和温度下的延迟缩放模型预测的行程</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清除</translation>
    </message>
    <message>
        <source>Close at the model&apos;s own horizon again</source>
        <translation>重新按模型自身的预测时域关闭</translation>
    </message>
    <message>
        <source>Stopping-delay map</source>
        <translation>停止延迟映射</translation>
    </message>
    <message>
        <source>Positioning results (*.json)</source>
        <translation>定位结果 (*.json)</translation>
    </message>
    <message>
        <source>%1 cannot be read</source>
        <translation>无法读取 %1</translation>
    </message>
    <message>
        <source>Stopping-delay map loaded</source>
        <translation>已加载停止延迟映射</translation>
    </message>
    <message>
        <source>Closing law: stopping-delay map, %1 ms now</source>
        <translation>关闭规则：停止延迟映射，当前 %1 ms</translation>
    </message>
    <message>
        <source>Closing law: the model&apos;s horizon, %1 ms</source>
        <translation>关闭规则：模型的预测时域，%1 ms</translation>
    </message>
    <message>
        <source>Scroll back over the last 10 minutes (the view pauses; End or Space: live again)</source>
        <translation>回看最近 10 分钟（视图暂停；End 或空格键：恢复实时）</translation>
    </message>
    <message>
        <source>Pause live view</source>
        <translation>暂停实时视图</translation>
    </message>
    <message>
        <source>Mark in live view</source>
        <translation>在实时视图中标记</translation>
    </message>
    <message>
        <source>PAUSED (acquiring) – Space: live</source>
        <translation>已暂停（仍在采集）– 空格键：实时</translation>
    </message>
    <message>
        <source>Mark %1</source>
        <translation>标记 %1</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::MainWindow</name>
    <message>
        <source>HydroCast</source>
        <translation>HydroCast</translation>
    </message>
    <message>
        <source>Limits OK</source>
        <translation>限值正常</translation>
    </message>
    <message>
        <source>ALARM: %1</source>
        <translation>报警：%1</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <source>&amp;Campaign</source>
        <translation>试验批次(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;New campaign…</source>
        <translation>新建试验批次(&amp;N)…</translation>
    </message>
    <message>
        <source>New campaign</source>
        <translation>新建试验批次</translation>
    </message>
    <message>
        <source>HydroCast campaigns (*.hcdb)</source>
        <translation>HydroCast 试验批次 (*.hcdb)</translation>
    </message>
    <message>
        <source>&amp;Open campaign…</source>
        <translation>打开试验批次(&amp;O)…</translation>
    </message>
    <message>
        <source>Open campaign</source>
        <translation>打开试验批次</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Export data and event log…</source>
        <translation>导出数据和事件日志(&amp;E)…</translation>
    </message>
    <message>
        <source>Export to folder</source>
        <translation>导出到文件夹</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>首选项(&amp;P)…</translation>
    </message>
    <message>
        <source>&amp;Source</source>
        <translation>数据源(&amp;S)</translation>
    </message>
    <message>
        <source>Data &amp;source and settings…</source>
        <translation>数据源及设置(&amp;S)…</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Experiment wizard…</source>
        <translation>试验向导(&amp;E)…</translation>
    </message>
    <message>
        <source>&amp;Manual recording</source>
        <translation>手动记录(&amp;M)</translation>
    </message>
    <message>
        <source>Emergency &amp;stop</source>
        <translation>急停(&amp;S)</translation>
    </message>
    <message>
        <source>emergency stop key</source>
        <translation>急停键</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <source>Experiment wizard</source>
        <translation>试验向导</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (F12)</source>
        <translation>急停 (F12)</translation>
    </message>
    <message>
        <source>emergency stop button</source>
        <translation>急停按钮</translation>
    </message>
    <message>
        <source>Resume run</source>
        <translation>继续运行</translation>
    </message>
    <message>
        <source>Strokes</source>
        <translation>行程</translation>
    </message>
    <message>
        <source>All kinds</source>
        <translation>全部类型</translation>
    </message>
    <message>
        <source>Filter messages…</source>
        <translation>筛选消息…</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>显示：</translation>
    </message>
    <message>
        <source>Event log</source>
        <translation>事件日志</translation>
    </message>
    <message>
        <source>No source</source>
        <translation>无数据源</translation>
    </message>
    <message>
        <source>No campaign</source>
        <translation>无试验批次</translation>
    </message>
    <message>
        <source>HydroCast – %1</source>
        <translation>HydroCast – %1</translation>
    </message>
    <message>
        <source>No campaign open</source>
        <translation>未打开试验批次</translation>
    </message>
    <message>
        <source>Campaign %1: %2 strokes stored, %3 complete, matrix of %4 conditions</source>
        <translation>试验批次 %1：已存储 %2 个行程，其中 %3 个完整，试验矩阵共 %4 个工况</translation>
    </message>
    <message>
        <source>The run of this campaign was interrupted. It resumes at condition %1 of %2.</source>
        <translation>该试验批次的运行已中断，将从第 %1 个工况（共 %2 个）继续。</translation>
    </message>
    <message>
        <source>Cannot create %1: %2</source>
        <translation>无法创建 %1：%2</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
    <message>
        <source>the data source was changed</source>
        <translation>数据源已更改</translation>
    </message>
    <message>
        <source>link up</source>
        <translation>连接已建立</translation>
    </message>
    <message>
        <source>link lost: %1</source>
        <translation>连接丢失：%1</translation>
    </message>
    <message>
        <source>Link up – %1 frames/s, %2 gaps (%3 lost), %4 reconnects</source>
        <translation>已连接 – %1 帧/s，%2 处间断（丢失 %3 帧），重连 %4 次</translation>
    </message>
    <message>
        <source>LINK DOWN: %1</source>
        <translation>连接中断：%1</translation>
    </message>
    <message>
        <source>New campaign for the experiment</source>
        <translation>为试验新建试验批次</translation>
    </message>
    <message>
        <source>The new language applies when HydroCast is started again.</source>
        <translation>新语言将在下次启动 HydroCast 时生效。</translation>
    </message>
    <message>
        <source>Exported %1 and its event log to %2</source>
        <translation>已将 %1 及其事件日志导出到 %2</translation>
    </message>
    <message>
        <source>Open or create a campaign to record.</source>
        <translation>请先打开或新建试验批次再记录。</translation>
    </message>
    <message>
        <source>manual recording started (stroke %1)</source>
        <translation>手动记录已开始（行程 %1）</translation>
    </message>
    <message>
        <source>manual recording stopped: %1 samples</source>
        <translation>手动记录已停止：%1 个采样点</translation>
    </message>
    <message>
        <source>HydroCast was closed</source>
        <translation>HydroCast 已关闭</translation>
    </message>
    <message>
        <source>setpoint</source>
        <translation>设定值</translation>
    </message>
    <message>
        <source>command</source>
        <translation>指令</translation>
    </message>
    <message>
        <source>confirm</source>
        <translation>确认</translation>
    </message>
    <message>
        <source>alarm</source>
        <translation>报警</translation>
    </message>
    <message>
        <source>link</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>info</source>
        <translation>信息</translation>
    </message>
    <message>
        <source>Rig</source>
        <translation>试验台</translation>
    </message>
    <message>
        <source>Training</source>
        <translation>训练</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Live view predicts with %1</source>
        <translation>实时视图使用 %1 进行预测</translation>
    </message>
    <message>
        <source>Model %1 not loaded: %2</source>
        <translation>模型 %1 未加载：%2</translation>
    </message>
    <message>
        <source>No port chosen for the %1 source; using the simulated rig.</source>
        <translation>未为 %1 数据源选择端口，改用仿真试验台。</translation>
    </message>
    <message>
        <source>Stopping-delay map not loaded: %1</source>
        <translation>未加载停止延迟映射：%1</translation>
    </message>
    <message>
        <source>&amp;Acceptance test…</source>
        <translation>出厂试验(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Seal wear across campaigns…</source>
        <translation>密封磨损趋势(&amp;S)…</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;User guide</source>
        <translation>用户指南(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>键盘快捷键(&amp;K)</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>键盘快捷键</translation>
    </message>
    <message>
        <source>&amp;Report a problem</source>
        <translation>报告问题(&amp;R)</translation>
    </message>
    <message>
        <source>Version, platform and the last event-log lines copied to the clipboard.</source>
        <translation>版本、平台和事件日志的最后几行已复制到剪贴板。</translation>
    </message>
    <message>
        <source>&amp;About HydroCast</source>
        <translation>关于 HydroCast(&amp;A)</translation>
    </message>
    <message>
        <source>About HydroCast</source>
        <translation>关于 HydroCast</translation>
    </message>
    <message>
        <source>the acceptance test holds the port</source>
        <translation>验收试验正在占用该端口</translation>
    </message>
    <message>
        <source>%1: held by the acceptance test</source>
        <translation>%1：被验收试验占用</translation>
    </message>
    <message>
        <source>acceptance test on %1</source>
        <translation>在 %1 上进行验收试验</translation>
    </message>
    <message>
        <source>acceptance test released %1</source>
        <translation>验收试验已释放 %1</translation>
    </message>
    <message>
        <source>%1 at %2 s</source>
        <translation>%1，位于 %2 s</translation>
    </message>
    <message>
        <source>Link up – %1 lines/s, lost lines not counted (no sequence column), %2 reconnects</source>
        <translation>链路正常 – %1 行/秒，无法统计丢失的行（无序号列），重连 %2 次</translation>
    </message>
    <message>
        <source>&amp;Import data…</source>
        <translation>导入数据(&amp;I)…</translation>
    </message>
    <message>
        <source>%1 not started: %2</source>
        <translation>%1 未启动：%2</translation>
    </message>
    <message>
        <source>Replay of %1</source>
        <translation>回放 %1</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::MatrixPage</name>
    <message>
        <source>Test matrix</source>
        <translation>试验矩阵</translation>
    </message>
    <message>
        <source>Steps 4–10: relief valve 25 load pressures (inner loop), inlet flows, oil temperatures (outer loop). Lists and ranges start:step:end.</source>
        <translation>步骤 4–10：溢流阀 25 的负载压力（内层循环）、进口流量、油温（外层循环）。可输入列表或范围“起始:步长:终止”。</translation>
    </message>
    <message>
        <source> L/min</source>
        <translation> L/min</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Load (MPa)</source>
        <translation>负载 (MPa)</translation>
    </message>
    <message>
        <source>Flow (L/min)</source>
        <translation>流量 (L/min)</translation>
    </message>
    <message>
        <source>Set on</source>
        <translation>调节元件</translation>
    </message>
    <message>
        <source>Oil (°C)</source>
        <translation>油温 (°C)</translation>
    </message>
    <message>
        <source>Reset to protocol defaults</source>
        <translation>恢复为规程默认值</translation>
    </message>
    <message>
        <source>Load pressures (MPa):</source>
        <translation>负载压力 (MPa)：</translation>
    </message>
    <message>
        <source>Inlet flows (L/min):</source>
        <translation>进口流量 (L/min)：</translation>
    </message>
    <message>
        <source>Valve 8 alone below:</source>
        <translation>低于此值仅用阀 8：</translation>
    </message>
    <message>
        <source>Oil temperatures (°C):</source>
        <translation>油温 (°C)：</translation>
    </message>
    <message>
        <source>Load pressures: %1</source>
        <translation>负载压力：%1</translation>
    </message>
    <message>
        <source>Inlet flows: %1</source>
        <translation>进口流量：%1</translation>
    </message>
    <message>
        <source>Oil temperatures: %1</source>
        <translation>油温：%1</translation>
    </message>
    <message>
        <source>Load pressures must lie in 0–25 MPa and flows in 0–20 L/min.</source>
        <translation>负载压力须在 0–25 MPa 之间，流量须在 0–20 L/min 之间。</translation>
    </message>
    <message>
        <source>%1 conditions (%2 loads × %3 flows × %4 temperatures)</source>
        <translation>%1 个工况（%2 个负载 × %3 个流量 × %4 个温度）</translation>
    </message>
    <message>
        <source>valve 8</source>
        <translation>阀 8</translation>
    </message>
    <message>
        <source>throttle 9</source>
        <translation>节流阀 9</translation>
    </message>
    <message>
        <source>No valid matrix</source>
        <translation>无有效矩阵</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::PlotPanel</name>
    <message>
        <source>Device time (s)</source>
        <translation>设备时间 (s)</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>首选项</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>MPa (megapascal)</source>
        <translation>MPa（兆帕）</translation>
    </message>
    <message>
        <source>bar</source>
        <translation>bar</translation>
    </message>
    <message>
        <source>L/min (litres per minute)</source>
        <translation>L/min（升每分钟）</translation>
    </message>
    <message>
        <source>mm (millimetres)</source>
        <translation>mm（毫米）</translation>
    </message>
    <message>
        <source>&amp;Pressure:</source>
        <translation>压力(&amp;P)：</translation>
    </message>
    <message>
        <source>&amp;Flow:</source>
        <translation>流量(&amp;F)：</translation>
    </message>
    <message>
        <source>&amp;Displacement:</source>
        <translation>位移(&amp;D)：</translation>
    </message>
    <message>
        <source>Appearance</source>
        <translation>外观</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>系统语言</translation>
    </message>
    <message>
        <source>Light</source>
        <translation>浅色</translation>
    </message>
    <message>
        <source>Dark</source>
        <translation>深色</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>语言(&amp;L)：</translation>
    </message>
    <message>
        <source>&amp;Theme:</source>
        <translation>主题(&amp;T)：</translation>
    </message>
    <message>
        <source>The new language applies to every window when HydroCast is started again.</source>
        <translation>新语言将在下次启动 HydroCast 后应用于所有窗口。</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::ResultsView</name>
    <message>
        <source>%1 rows to %2</source>
        <translation>%1 行已写入 %2</translation>
    </message>
    <message>
        <source>%1 (%2 pages, %3 kB)</source>
        <translation>%1（%2 页，%3 kB）</translation>
    </message>
    <message>
        <source>model file (.json)</source>
        <translation>模型文件 (.json)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Model file</source>
        <translation>模型文件</translation>
    </message>
    <message>
        <source>HydroCast model (*.json)</source>
        <translation>HydroCast 模型 (*.json)</translation>
    </message>
    <message>
        <source>Evaluate</source>
        <translation>评估</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Export weights</source>
        <translation>导出权重</translation>
    </message>
    <message>
        <source>JSON (model file)</source>
        <translation>JSON（模型文件）</translation>
    </message>
    <message>
        <source>CSV (weights, scalers)</source>
        <translation>CSV（权重、归一化参数）</translation>
    </message>
    <message>
        <source>C99 header and source</source>
        <translation>C99 头文件和源文件</translation>
    </message>
    <message>
        <source>Folder for the exported weights</source>
        <translation>导出权重的文件夹</translation>
    </message>
    <message>
        <source>weights</source>
        <translation>权重</translation>
    </message>
    <message>
        <source>%1 files in %2</source>
        <translation>%2 中的 %1 个文件</translation>
    </message>
    <message>
        <source>Export data (CSV)…</source>
        <translation>导出数据 (CSV)…</translation>
    </message>
    <message>
        <source>Campaign data</source>
        <translation>试验批次数据</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>data</source>
        <translation>数据</translation>
    </message>
    <message>
        <source>Export report…</source>
        <translation>导出报告…</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>报告</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation>PDF (*.pdf);;HTML (*.html)</translation>
    </message>
    <message>
        <source>report</source>
        <translation>报告</translation>
    </message>
    <message>
        <source>Model:</source>
        <translation>模型：</translation>
    </message>
    <message>
        <source>Choose a model and press Evaluate.</source>
        <translation>请选择模型并点击“评估”。</translation>
    </message>
    <message>
        <source>Open a campaign and choose a model file first.</source>
        <translation>请先打开试验批次并选择模型文件。</translation>
    </message>
    <message>
        <source>Evaluation failed: %1</source>
        <translation>评估失败：%1</translation>
    </message>
    <message>
        <source>Evaluating %1 on the test strokes of %2…</source>
        <translation>正在用 %2 的测试行程评估 %1…</translation>
    </message>
    <message>
        <source>%1 – %2 sections, %3 tables, %4 charts (generated %5)</source>
        <translation>%1 – %2 节，%3 个表格，%4 个图表（生成于 %5）</translation>
    </message>
    <message>
        <source>Exported %1: %2</source>
        <translation>已导出%1：%2</translation>
    </message>
    <message>
        <source>Export of %1 failed: %2</source>
        <translation>%1导出失败：%2</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>正在导出%1…</translation>
    </message>
    <message>
        <source>Wait for the running job to finish.</source>
        <translation>请等待当前任务完成。</translation>
    </message>
    <message>
        <source>positioning results (hydrocast-cli position --json), optional</source>
        <translation>定位结果（hydrocast-cli position --json），可选</translation>
    </message>
    <message>
        <source>With a positioning file the stop errors of the valve-closing strategies are shown per condition.</source>
        <translation>提供定位文件时，按工况显示各关阀策略的停止误差。</translation>
    </message>
    <message>
        <source>Positioning:</source>
        <translation>定位：</translation>
    </message>
    <message>
        <source>Positioning results</source>
        <translation>定位结果</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Stroke:</source>
        <translation>行程：</translation>
    </message>
    <message>
        <source>by load</source>
        <translation>按负载</translation>
    </message>
    <message>
        <source>by flow</source>
        <translation>按流量</translation>
    </message>
    <message>
        <source>by temperature</source>
        <translation>按温度</translation>
    </message>
    <message>
        <source>by scenario</source>
        <translation>按工况</translation>
    </message>
    <message>
        <source>Order:</source>
        <translation>排序：</translation>
    </message>
    <message>
        <source>stroke %1 – %2, %3, %4</source>
        <translation>行程 %1 – %2，%3，%4</translation>
    </message>
    <message>
        <source>Zoom both curves to a phase of the stroke</source>
        <translation>将两条曲线缩放到行程的某一阶段</translation>
    </message>
    <message>
        <source>Phase:</source>
        <translation>阶段：</translation>
    </message>
    <message>
        <source>whole stroke</source>
        <translation>整个行程</translation>
    </message>
    <message>
        <source>%1, %2 – %3 s</source>
        <translation>%1，%2 – %3 秒</translation>
    </message>
    <message>
        <source>start-up</source>
        <translation>启动</translation>
    </message>
    <message>
        <source>steady</source>
        <translation>稳态</translation>
    </message>
    <message>
        <source>disturbed</source>
        <translation>扰动</translation>
    </message>
    <message>
        <source>stopping</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>unlabelled</source>
        <translation>未标注</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::RunPage</name>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>Each condition: set, wait, extend and record, validate, retract, next.</source>
        <translation>每个工况：设定、等待、伸出并记录、校验、缩回、下一个。</translation>
    </message>
    <message>
        <source>%v of %m strokes</source>
        <translation>%v / %m 个行程</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Redo stroke</source>
        <translation>重做行程</translation>
    </message>
    <message>
        <source>Skip condition</source>
        <translation>跳过工况</translation>
    </message>
    <message>
        <source>Done – confirm</source>
        <translation>完成 – 确认</translation>
    </message>
    <message>
        <source>paused by the operator</source>
        <translation>已由操作员暂停</translation>
    </message>
    <message>
        <source>Condition %1 of %2: load %3 MPa, flow %4 L/min (%5), oil %6 °C</source>
        <translation>工况 %1 / %2：负载 %3 MPa，流量 %4 L/min（%5），油温 %6 °C</translation>
    </message>
    <message>
        <source>valve 8</source>
        <translation>阀 8</translation>
    </message>
    <message>
        <source>throttle 9</source>
        <translation>节流阀 9</translation>
    </message>
    <message>
        <source>✔ in tolerance</source>
        <translation>✔ 在允差内</translation>
    </message>
    <message>
        <source>✘ out of tolerance</source>
        <translation>✘ 超出允差</translation>
    </message>
    <message>
        <source>Paused: %1</source>
        <translation>已暂停：%1</translation>
    </message>
    <message>
        <source>All conditions done.</source>
        <translation>所有工况均已完成。</translation>
    </message>
    <message>
        <source>Estimated time to the end: %1</source>
        <translation>预计剩余时间：%1</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>继续</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::SafetyMonitor</name>
    <message>
        <source>pressure %1 MPa above the limit of %2 MPa</source>
        <translation>压力 %1 MPa 超过限值 %2 MPa</translation>
    </message>
    <message>
        <source>oil temperature %1 °C above the limit of %2 °C</source>
        <translation>油温 %1 °C 超过限值 %2 °C</translation>
    </message>
    <message>
        <source>pressure %1 MPa near the limit of %2 MPa</source>
        <translation>压力 %1 MPa 接近限值 %2 MPa</translation>
    </message>
    <message>
        <source>oil temperature %1 °C near the limit of %2 °C</source>
        <translation>油温 %1 °C 接近限值 %2 °C</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <source>alarm: %1</source>
        <translation>报警：%1</translation>
    </message>
    <message>
        <source>emergency stop: valves 7 and 17 centred, heater off (%1)</source>
        <translation>急停：阀 7 和阀 17 已回中位，加热器已关闭（%1）</translation>
    </message>
    <message>
        <source>emergency stop: centre valves 7 and 17 and switch the heater off now (%1)</source>
        <translation>急停：请立即将阀 7 和阀 17 回中位并关闭加热器（%1）</translation>
    </message>
    <message>
        <source>emergency stop acknowledged</source>
        <translation>急停已确认</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::SourceDialog</name>
    <message>
        <source>Data source</source>
        <translation>数据源</translation>
    </message>
    <message>
        <source>Built-in simulated rig</source>
        <translation>内置仿真试验台</translation>
    </message>
    <message>
        <source>Serial port (DAQ line protocol)</source>
        <translation>串口（数据采集行协议）</translation>
    </message>
    <message>
        <source>Modbus RTU</source>
        <translation>Modbus RTU</translation>
    </message>
    <message>
        <source>File replay</source>
        <translation>文件回放</translation>
    </message>
    <message>
        <source> × real time</source>
        <translation> × 实时</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>速度：</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>端口：</translation>
    </message>
    <message>
        <source>Baud rate:</source>
        <translation>波特率：</translation>
    </message>
    <message>
        <source>Unit address:</source>
        <translation>从站地址：</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Campaign file to replay</source>
        <translation>要回放的试验批次文件</translation>
    </message>
    <message>
        <source>HydroCast campaigns (*.hcdb)</source>
        <translation>HydroCast 试验批次 (*.hcdb)</translation>
    </message>
    <message>
        <source>Campaign file:</source>
        <translation>试验批次文件：</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>数据源：</translation>
    </message>
    <message>
        <source>Serial port (one line of numbers per sample)</source>
        <translation>串口（每个采样一行数字）</translation>
    </message>
    <message>
        <source>the device&apos;s text profile (JSON): columns, units, delimiter</source>
        <translation>设备的文本配置文件（JSON）：列、单位、分隔符</translation>
    </message>
    <message>
        <source>Text profile</source>
        <translation>文本配置文件</translation>
    </message>
    <message>
        <source>Text profiles (*.json)</source>
        <translation>文本配置文件 (*.json)</translation>
    </message>
    <message>
        <source>Profile:</source>
        <translation>配置文件：</translation>
    </message>
    <message>
        <source>Modbus TCP (Ethernet I/O module)</source>
        <translation>Modbus TCP（以太网 I/O 模块）</translation>
    </message>
    <message>
        <source>the map&apos;s</source>
        <translation>按寄存器映射</translation>
    </message>
    <message>
        <source>Ethernet I/O module, 0–10 V inputs</source>
        <translation>以太网 I/O 模块，0–10 V 输入</translation>
    </message>
    <message>
        <source>HydroCast simulated rig (takes set points)</source>
        <translation>HydroCast 仿真试验台（接受设定值）</translation>
    </message>
    <message>
        <source>Generic float32 module</source>
        <translation>通用 float32 模块</translation>
    </message>
    <message>
        <source>Address:</source>
        <translation>地址：</translation>
    </message>
    <message>
        <source>TCP port:</source>
        <translation>TCP 端口：</translation>
    </message>
    <message>
        <source>Unit id:</source>
        <translation>单元号：</translation>
    </message>
    <message>
        <source>Register map:</source>
        <translation>寄存器映射：</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::StrokeListModel</name>
    <message>
        <source>Stroke</source>
        <translation>行程</translation>
    </message>
    <message>
        <source>Condition</source>
        <translation>工况</translation>
    </message>
    <message>
        <source>Load (MPa)</source>
        <translation>负载 (MPa)</translation>
    </message>
    <message>
        <source>Flow (L/min)</source>
        <translation>流量 (L/min)</translation>
    </message>
    <message>
        <source>Oil (°C)</source>
        <translation>油温 (°C)</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>原因</translation>
    </message>
    <message>
        <source>manual</source>
        <translation>手动</translation>
    </message>
    <message>
        <source> (valve 8)</source>
        <translation>（阀 8）</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>完整</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>已剔除</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>记录中</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::TrainingRun</name>
    <message>
        <source>a training is running already</source>
        <translation>已有训练正在运行</translation>
    </message>
    <message>
        <source>no campaign to train on: open or record one first</source>
        <translation>没有可用于训练的试验批次：请先打开或记录一个</translation>
    </message>
    <message>
        <source>no model file given</source>
        <translation>未指定模型文件</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::TrainingView</name>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 分 %2 秒</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>数据</translation>
    </message>
    <message>
        <source>no campaign open</source>
        <translation>未打开试验批次</translation>
    </message>
    <message>
        <source>Campaign:</source>
        <translation>试验批次：</translation>
    </message>
    <message>
        <source>model file (.json)</source>
        <translation>模型文件 (.json)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Model file</source>
        <translation>模型文件</translation>
    </message>
    <message>
        <source>HydroCast model (*.json)</source>
        <translation>HydroCast 模型 (*.json)</translation>
    </message>
    <message>
        <source>Model file:</source>
        <translation>模型文件：</translation>
    </message>
    <message>
        <source>Split:</source>
        <translation>数据划分：</translation>
    </message>
    <message>
        <source>by stroke, 6 : 2 : 2 (training : validation : test)</source>
        <translation>按行程划分，6 : 2 : 2（训练 : 验证 : 测试）</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>随机种子：</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Horizon:</source>
        <translation>预测时域：</translation>
    </message>
    <message>
        <source>Node search</source>
        <translation>节点数搜索</translation>
    </message>
    <message>
        <source>Quick: 3 node counts, 3 folds</source>
        <translation>快速：3 个节点数，3 折</translation>
    </message>
    <message>
        <source>Full: every node count</source>
        <translation>完整：每个节点数</translation>
    </message>
    <message>
        <source>Search:</source>
        <translation>搜索：</translation>
    </message>
    <message>
        <source>Folds (full search):</source>
        <translation>折数（完整搜索）：</translation>
    </message>
    <message>
        <source>Stage 1 (flow) nodes:</source>
        <translation>第 1 级（流量）节点数：</translation>
    </message>
    <message>
        <source>Stage 2 (next state) nodes, each layer:</source>
        <translation>第 2 级（下一状态）每层节点数：</translation>
    </message>
    <message>
        <source>Stage 3 (displacement) nodes:</source>
        <translation>第 3 级（位移）节点数：</translation>
    </message>
    <message>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <source>Paper&apos;s rule</source>
        <translation>论文规则</translation>
    </message>
    <message>
        <source>Fewest nodes within 5 %</source>
        <translation>5 % 以内取最少节点</translation>
    </message>
    <message>
        <source>Smallest CV error; for stage 2 the fewest nodes with every output within 10 % of its best</source>
        <translation>交叉验证误差最小；第 2 级取使每个输出都在其最佳值 10 % 以内的最少节点</translation>
    </message>
    <message>
        <source>The fewest hidden nodes whose CV RMSE is within 5 % of the best</source>
        <translation>交叉验证 RMSE 在最佳值 5 % 以内的最少隐含层节点</translation>
    </message>
    <message>
        <source>Pick rule:</source>
        <translation>选择规则：</translation>
    </message>
    <message>
        <source>Levenberg–Marquardt</source>
        <translation>Levenberg–Marquardt 算法</translation>
    </message>
    <message>
        <source>Paper preset (batch BP, ω(t))</source>
        <translation>论文预设（批量 BP，ω(t)）</translation>
    </message>
    <message>
        <source>MATLAB trainlm semantics, early stopping on the validation strokes</source>
        <translation>与 MATLAB trainlm 一致，依据验证行程提前停止</translation>
    </message>
    <message>
        <source>Batch backpropagation, learning rate 0.03, at most 2000 iterations, the adaptive decreasing weight ω(t)</source>
        <translation>批量反向传播，学习率 0.03，最多 2000 次迭代，自适应递减权重 ω(t)</translation>
    </message>
    <message>
        <source>Trainer:</source>
        <translation>训练算法：</translation>
    </message>
    <message>
        <source>Train</source>
        <translation>训练</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Ready.</source>
        <translation>就绪。</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>正在取消…</translation>
    </message>
    <message>
        <source>%1 – %2 % – about %3 left</source>
        <translation>%1 – %2 % – 约剩 %3</translation>
    </message>
    <message>
        <source>paper&apos;s rule</source>
        <translation>论文规则</translation>
    </message>
    <message>
        <source>fewest nodes</source>
        <translation>最少节点</translation>
    </message>
    <message>
        <source>the paper reports</source>
        <translation>论文报告值</translation>
    </message>
    <message>
        <source>Stage %1</source>
        <translation>第 %1 级</translation>
    </message>
    <message>
        <source>Model written to %1 in %2.</source>
        <translation>模型已写入 %1，用时 %2。</translation>
    </message>
    <message>
        <source>Training failed: %1</source>
        <translation>训练失败：%1</translation>
    </message>
    <message>
        <source>Training cancelled; no model was written.</source>
        <translation>训练已取消；未写入模型。</translation>
    </message>
    <message>
        <source>Loading the campaign…</source>
        <translation>正在加载试验批次…</translation>
    </message>
    <message>
        <source>CV error over hidden nodes (paper Figs. 8, 9, 13)</source>
        <translation>交叉验证误差随隐含层节点数的变化（论文图 8、9、13）</translation>
    </message>
    <message>
        <source>stage 1 (flow)</source>
        <translation>第 1 级（流量）</translation>
    </message>
    <message>
        <source>stage 3 (displacement)</source>
        <translation>第 3 级（位移）</translation>
    </message>
    <message>
        <source>single BP, one layer</source>
        <translation>单 BP 网络，单隐含层</translation>
    </message>
    <message>
        <source>Inputs and targets</source>
        <translation>输入与目标</translation>
    </message>
    <message>
        <source>two-point (paper)</source>
        <translation>两点差分（论文）</translation>
    </message>
    <message>
        <source> samples</source>
        <translation> 个采样</translation>
    </message>
    <message>
        <source>The displacement change dx from the least-squares slope over the last N samples, as the kinematic baseline fits it; the paper uses the two-point change over the window</source>
        <translation>位移变化 dx 取最近 N 个采样的最小二乘斜率，与运动学基线的拟合相同；论文使用窗口内的两点变化</translation>
    </message>
    <message>
        <source>Displacement history:</source>
        <translation>位移历史：</translation>
    </message>
    <message>
        <source>Stage 2 learns:</source>
        <translation>第 2 级学习：</translation>
    </message>
    <message>
        <source>each state&apos;s change over the horizon</source>
        <translation>各状态在预测时长内的变化</translation>
    </message>
    <message>
        <source>the next state itself (version 1)</source>
        <translation>下一状态本身（第 1 版）</translation>
    </message>
    <message>
        <source>Stage 2 loss:</source>
        <translation>第 2 级损失：</translation>
    </message>
    <message>
        <source>each output weighed by its noise</source>
        <translation>各输出按其噪声加权</translation>
    </message>
    <message>
        <source>every output alike (version 1)</source>
        <translation>各输出同等（第 1 版）</translation>
    </message>
    <message>
        <source>Single BP inputs:</source>
        <translation>单网络输入：</translation>
    </message>
    <message>
        <source>the paper&apos;s (with the measured flow)</source>
        <translation>论文的输入（含实测流量）</translation>
    </message>
    <message>
        <source>the cascade&apos;s (without the measured flow)</source>
        <translation>级联的输入（不含实测流量）</translation>
    </message>
    <message>
        <source>Single BP and stage 3 learn:</source>
        <translation>单网络与第 3 级学习：</translation>
    </message>
    <message>
        <source>the change x1 − x0 (paper)</source>
        <translation>变化量 x1 − x0（论文）</translation>
    </message>
    <message>
        <source>x1 over the kinematic extrapolation</source>
        <translation>x1 相对运动学外推的偏差</translation>
    </message>
    <message>
        <source>Stage 1 learns:</source>
        <translation>第一级学习：</translation>
    </message>
    <message>
        <source>the measured flow, shifted by the sensor&apos;s lag</source>
        <translation>实测流量，按传感器滞后平移</translation>
    </message>
    <message>
        <source>the measured flow at t0</source>
        <translation>t0 时刻的实测流量</translation>
    </message>
    <message>
        <source>the flow from the displacement (eq. 20; no flow meter needed)</source>
        <translation>由位移求得的流量（式 20；无需流量计）</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::TrendDialog</name>
    <message>
        <source>Seal wear</source>
        <translation>密封磨损</translation>
    </message>
    <message>
        <source>Add campaigns…</source>
        <translation>添加试验数据…</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清空</translation>
    </message>
    <message>
        <source>Warn at a change above</source>
        <translation>变化超过此值时警告</translation>
    </message>
    <message>
        <source>Add the campaigns of one cylinder (acceptance runs or prediction campaigns).</source>
        <translation>添加同一液压缸的试验数据（出厂试验或预测试验）。</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>日期</translation>
    </message>
    <message>
        <source>Campaign</source>
        <translation>试验数据</translation>
    </message>
    <message>
        <source>Internal leakage [mL/min]</source>
        <translation>内泄漏 [mL/min]</translation>
    </message>
    <message>
        <source>Starting pressure, extending [MPa]</source>
        <translation>启动压力（伸出）[MPa]</translation>
    </message>
    <message>
        <source>Starting pressure, retracting [MPa]</source>
        <translation>启动压力（缩回）[MPa]</translation>
    </message>
    <message>
        <source>eq. 17 K1 [m³/(s·Pa)]</source>
        <translation>式 17 K1 [m³/(s·Pa)]</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>Campaigns of one cylinder</source>
        <translation>同一液压缸的试验数据</translation>
    </message>
    <message>
        <source>Campaigns (*.hcdb)</source>
        <translation>试验数据 (*.hcdb)</translation>
    </message>
    <message>
        <source>Reading %1 campaigns…</source>
        <translation>正在读取 %1 个试验数据…</translation>
    </message>
    <message>
        <source>Internal leakage over time</source>
        <translation>内泄漏随时间变化</translation>
    </message>
    <message>
        <source>days after the first test</source>
        <translation>首次试验后的天数</translation>
    </message>
    <message>
        <source>internal leakage</source>
        <translation>内泄漏</translation>
    </message>
    <message>
        <source>acceptance run</source>
        <translation>出厂试验</translation>
    </message>
    <message>
        <source>eq. 17 K1 × 10 MPa (ordinary strokes)</source>
        <translation>式 17 K1 × 10 MPa（普通行程）</translation>
    </message>
    <message>
        <source>No campaign with a cylinder serial number.</source>
        <translation>没有带液压缸序列号的试验数据。</translation>
    </message>
    <message>
        <source>Cylinder %1: %2 campaigns</source>
        <translation>液压缸 %1：%2 个试验数据</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::Units</name>
    <message>
        <source>missing</source>
        <translation>缺失</translation>
    </message>
    <message>
        <source>Pressure (%1)</source>
        <translation>压力 (%1)</translation>
    </message>
    <message>
        <source>Flow (%1)</source>
        <translation>流量 (%1)</translation>
    </message>
    <message>
        <source>Temperature (%1)</source>
        <translation>温度 (%1)</translation>
    </message>
    <message>
        <source>Displacement (%1)</source>
        <translation>位移 (%1)</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::UserGuideDialog</name>
    <message>
        <source>HydroCast user guide</source>
        <translation>HydroCast 用户指南</translation>
    </message>
    <message>
        <source>The user guide is not built into this copy of HydroCast.</source>
        <translation>此版本的 HydroCast 未内置用户指南。</translation>
    </message>
</context>
</TS>
