<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>Options</name>
    <message>
        <source>worker threads for analysis jobs (default: cores - 1)</source>
        <translation>分析任务的工作线程数（默认：核心数 − 1）</translation>
    </message>
    <message>
        <source>worker threads reserved for camera jobs (one per camera)</source>
        <translation>为相机任务保留的工作线程数（每台相机一个）</translation>
    </message>
    <message>
        <source>finished jobs kept in the history</source>
        <translation>历史记录中保留的已完成任务数</translation>
    </message>
    <message>
        <source>shortest interval between progress updates of one job, in ms</source>
        <translation>同一任务两次进度更新之间的最短间隔（毫秒）</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>cannot read %1</source>
        <translation>无法读取 %1</translation>
    </message>
</context>
<context>
    <name>SelfTest</name>
    <message>
        <source>Self-test</source>
        <translation>自检</translation>
    </message>
    <message>
        <source>Resources folder</source>
        <translation>资源文件夹</translation>
    </message>
    <message>
        <source>Data folder write/read</source>
        <translation>数据文件夹读写</translation>
    </message>
    <message>
        <source>Image codec round trip</source>
        <translation>图像编解码往返</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::AboutDialog</name>
    <message>
        <source>About FabricQA</source>
        <translation>关于 FabricQA</translation>
    </message>
    <message>
        <source>FabricQA %1</source>
        <translation>FabricQA %1</translation>
    </message>
    <message>
        <source>A workstation for textile QA labs: it reconstructs a fabric specimen&apos;s surface in 3D from a calibrated stereo pair of cameras and grades wrinkling and pilling from it.</source>
        <translation>面向纺织品质检实验室的工作站：利用经过标定的双目相机对织物试样表面进行三维重建，并据此评定起皱和起球等级。</translation>
    </message>
    <message>
        <source>Library</source>
        <translation>库</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>版本</translation>
    </message>
    <message>
        <source>&amp;Copy versions</source>
        <translation>复制版本信息(&amp;C)</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CameraPreview</name>
    <message>
        <source>Clipping: %1 % white, %2 % black - adjust the exposure</source>
        <translation>像素饱和：白 %1 %，黑 %2 % - 请调整曝光</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <source>DISCONNECTED</source>
        <translation>已断开</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>已关闭</translation>
    </message>
    <message>
        <source>%1 | %2 x %3 | %4 fps | sharpness %5</source>
        <translation>%1 | %2 x %3 | %4 fps | 清晰度 %5</translation>
    </message>
    <message>
        <source> | live view off</source>
        <translation> | 实时画面已关闭</translation>
    </message>
    <message>
        <source>Live view is off</source>
        <translation>实时画面已关闭</translation>
    </message>
    <message>
        <source>%1 camera: %2 (%3)</source>
        <translation>%1相机：%2（%3）</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>SIMULATED</source>
        <translation>模拟</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CapturePanel</name>
    <message>
        <source>Specimen %1: capturing, then grading (see the Jobs dock). You can enter the next specimen now.</source>
        <translation>试样 %1：正在采集，随后评级（见“任务”面板）。现在可以录入下一个试样。</translation>
    </message>
    <message>
        <source>Specimen</source>
        <translation>试样</translation>
    </message>
    <message>
        <source>Specimen &amp;ID:</source>
        <translation>试样编号(&amp;I)：</translation>
    </message>
    <message>
        <source>&amp;Lot:</source>
        <translation>批号(&amp;L)：</translation>
    </message>
    <message>
        <source>&amp;Fabric:</source>
        <translation>织物(&amp;F)：</translation>
    </message>
    <message>
        <source>Fi&amp;bre content:</source>
        <translation>纤维成分(&amp;B)：</translation>
    </message>
    <message>
        <source>C&amp;onstruction:</source>
        <translation>织物结构(&amp;O)：</translation>
    </message>
    <message>
        <source>Colo&amp;ur:</source>
        <translation>颜色(&amp;U)：</translation>
    </message>
    <message>
        <source>Test &amp;method:</source>
        <translation>测试方法(&amp;M)：</translation>
    </message>
    <message>
        <source>&amp;Cycles (wash / abrasion):</source>
        <translation>循环次数（洗涤 / 摩擦）(&amp;C)：</translation>
    </message>
    <message>
        <source>O&amp;perator:</source>
        <translation>操作员(&amp;P)：</translation>
    </message>
    <message>
        <source>scan or type, Enter starts</source>
        <translation>扫码或输入，按 Enter 开始</translation>
    </message>
    <message>
        <source>SIMULATED specimen (no camera attached)</source>
        <translation>模拟试样（未连接相机）</translation>
    </message>
    <message>
        <source>The simulated rig renders this specimen; it is not a real measurement.</source>
        <translation>此试样由模拟装置渲染生成，并非真实测量。</translation>
    </message>
    <message>
        <source>Texture:</source>
        <translation>纹理：</translation>
    </message>
    <message>
        <source>Wrinkle severity (0-1):</source>
        <translation>起皱程度（0-1）：</translation>
    </message>
    <message>
        <source>Pilling grade (5-1):</source>
        <translation>起球等级（5-1）：</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>随机种子：</translation>
    </message>
    <message>
        <source>Captures at %1 x %2 (scale %3; setting capture/simulated_scale).</source>
        <translation>采集分辨率为 %1 x %2（缩放 %3；设置项 capture/simulated_scale）。</translation>
    </message>
    <message>
        <source>Capture &amp;&amp; Grade</source>
        <translation>采集 &amp;&amp; 评级</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CaptureSession</name>
    <message>
        <source>Capture %1</source>
        <translation>采集 %1</translation>
    </message>
    <message>
        <source>Grade %1</source>
        <translation>评级 %1</translation>
    </message>
    <message>
        <source>Enter or scan a specimen ID first.</source>
        <translation>请先输入或扫描试样编号。</translation>
    </message>
    <message>
        <source>Specimen ID &quot;%1&quot; is being captured or graded right now; use a new ID.</source>
        <translation>试样编号“%1”正在采集或评级中，请使用新的编号。</translation>
    </message>
    <message>
        <source>Specimen ID &quot;%1&quot; is already used in %2; every specimen needs its own ID.</source>
        <translation>试样编号“%1”已在 %2 中使用；每个试样都需要唯一的编号。</translation>
    </message>
    <message>
        <source>The results database cannot be read: %1</source>
        <translation>无法读取结果数据库：%1</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>Capture failed: %1</source>
        <translation>采集失败：%1</translation>
    </message>
    <message>
        <source>Grading failed: %1</source>
        <translation>评级失败：%1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::HistoryPanel</name>
    <message>
        <source>No results yet: %1 does not exist.</source>
        <translation>暂无结果：%1 不存在。</translation>
    </message>
    <message>
        <source> (overridden)</source>
        <translation>（已人工修正）</translation>
    </message>
    <message numerus="yes">
        <source>%n result(s) in %1</source>
        <translation>
            <numerusform>%1 中有 %n 条结果</numerusform>
        </translation>
    </message>
    <message>
        <source>From</source>
        <translation>从</translation>
    </message>
    <message>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <source>Lot:</source>
        <translation>批号：</translation>
    </message>
    <message>
        <source>Specimen:</source>
        <translation>试样：</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>方法：</translation>
    </message>
    <message>
        <source>any</source>
        <translation>全部</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>搜索</translation>
    </message>
    <message>
        <source>Captured (UTC)</source>
        <translation>采集时间（UTC）</translation>
    </message>
    <message>
        <source>Specimen</source>
        <translation>试样</translation>
    </message>
    <message>
        <source>Lot</source>
        <translation>批号</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>Smoothness</source>
        <translation>平整度</translation>
    </message>
    <message>
        <source>Pilling</source>
        <translation>起球</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::JobTableModel</name>
    <message>
        <source>Queued</source>
        <translation>排队中</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1/%2 %3</source>
        <translation>%1/%2 %3</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Job</source>
        <translation>任务</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>阶段</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>进度</translation>
    </message>
    <message>
        <source>Elapsed</source>
        <translation>用时</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>错误</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::JobsDock</name>
    <message>
        <source>Jobs</source>
        <translation>任务</translation>
    </message>
    <message>
        <source>Clear finished</source>
        <translation>清除已结束任务</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::LivePreview</name>
    <message>
        <source>Stop live view</source>
        <translation>停止实时画面</translation>
    </message>
    <message>
        <source>Start live view</source>
        <translation>开始实时画面</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::LogDock</name>
    <message numerus="yes">
        <source>%n log line(s) not shown here (too many at once); the log file has them</source>
        <translation>
            <numerusform>此处未显示 %n 行日志（同时产生过多）；日志文件中有完整记录</numerusform>
        </translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>&amp;Show:</source>
        <translation>显示(&amp;S)：</translation>
    </message>
    <message>
        <source>Debug and above</source>
        <translation>调试及以上</translation>
    </message>
    <message>
        <source>Info and above</source>
        <translation>信息及以上</translation>
    </message>
    <message>
        <source>Warnings and errors</source>
        <translation>警告和错误</translation>
    </message>
    <message>
        <source>Errors only</source>
        <translation>仅错误</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清空</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::MainWindow</name>
    <message>
        <source>%1 finished in %2</source>
        <translation>%1 已完成，用时 %2</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 失败：%2</translation>
    </message>
    <message>
        <source>FabricQA</source>
        <translation>FabricQA</translation>
    </message>
    <message>
        <source>FabricQA - %1</source>
        <translation>FabricQA - %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open Data Folder</source>
        <translation>打开数据文件夹(&amp;O)</translation>
    </message>
    <message>
        <source>Show the folder where sessions and results are kept</source>
        <translation>显示存放会话和结果的文件夹</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>Toolbar</source>
        <translation>工具栏</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Self-test</source>
        <translation>自检(&amp;S)</translation>
    </message>
    <message>
        <source>Check the resources folder, the data folder and the image codecs in a short job</source>
        <translation>通过一个简短任务检查资源文件夹、数据文件夹和图像编解码器</translation>
    </message>
    <message>
        <source>S&amp;ettings...</source>
        <translation>设置(&amp;E)…</translation>
    </message>
    <message>
        <source>Language, lab name, data folder, log level and job queue</source>
        <translation>语言、实验室名称、数据文件夹、日志级别和任务队列</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About FabricQA</source>
        <translation>关于 FabricQA(&amp;A)</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>关于 Qt(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Installation and Paths</source>
        <translation>安装与路径(&amp;I)</translation>
    </message>
    <message>
        <source>Capture &amp;&amp; Grade</source>
        <translation>采集 &amp;&amp; 评级</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>History</source>
        <translation>历史记录</translation>
    </message>
    <message>
        <source>Installation</source>
        <translation>安装</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::OptionForm</name>
    <message>
        <source>default: %1</source>
        <translation>默认值：%1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::OverrideDialog</name>
    <message>
        <source>Override the %1 grade</source>
        <translation>人工修正 %1 等级</translation>
    </message>
    <message>
        <source>Why the measured grade is wrong (kept in the audit log and shown in reports)</source>
        <translation>测得等级有误的原因（记入审计日志并显示在报告中）</translation>
    </message>
    <message>
        <source>Measured grade:</source>
        <translation>测得等级：</translation>
    </message>
    <message>
        <source>New grade:</source>
        <translation>新等级：</translation>
    </message>
    <message>
        <source>Who:</source>
        <translation>修正人：</translation>
    </message>
    <message>
        <source>Reason (required):</source>
        <translation>原因（必填）：</translation>
    </message>
    <message>
        <source>An override needs a reason.</source>
        <translation>人工修正必须填写原因。</translation>
    </message>
    <message>
        <source>An override needs the name of who makes it.</source>
        <translation>人工修正必须填写修正人姓名。</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::ResultPanel</name>
    <message>
        <source>No stored result for specimen %1 in %2.</source>
        <translation>%2 中没有试样 %1 的已存结果。</translation>
    </message>
    <message>
        <source>Specimen %1</source>
        <translation>试样 %1</translation>
    </message>
    <message>
        <source>No result yet</source>
        <translation>暂无结果</translation>
    </message>
    <message>
        <source>Capture &amp; Grade a specimen or open one from the history.</source>
        <translation>请通过“采集 &amp; 评级”处理一个试样，或从历史记录中打开一个。</translation>
    </message>
    <message>
        <source>lot %1</source>
        <translation>批号 %1</translation>
    </message>
    <message>
        <source>%1 cycles</source>
        <translation>%1 次循环</translation>
    </message>
    <message>
        <source>captured %1</source>
        <translation>采集于 %1</translation>
    </message>
    <message>
        <source>operator %1</source>
        <translation>操作员 %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;incomplete pair&lt;/b&gt;</source>
        <translation>&lt;b&gt;图像对不完整&lt;/b&gt;</translation>
    </message>
    <message>
        <source>%1 smoothness</source>
        <translation>%1 平整度</translation>
    </message>
    <message>
        <source>%1 pilling</source>
        <translation>%1 起球</translation>
    </message>
    <message>
        <source>continuous score %1</source>
        <translation>连续评分 %1</translation>
    </message>
    <message>
        <source>confidence %1</source>
        <translation>置信度 %1</translation>
    </message>
    <message>
        <source>overridden by %1 (measured %2): %3</source>
        <translation>由 %1 人工修正（测得 %2）：%3</translation>
    </message>
    <message>
        <source>model %1</source>
        <translation>模型 %1</translation>
    </message>
    <message>
        <source>Override...</source>
        <translation>人工修正…</translation>
    </message>
    <message>
        <source>Photo</source>
        <translation>照片</translation>
    </message>
    <message>
        <source>Wrinkle map</source>
        <translation>起皱图</translation>
    </message>
    <message>
        <source>Pill map</source>
        <translation>起球图</translation>
    </message>
    <message>
        <source>Range map</source>
        <translation>深度图</translation>
    </message>
    <message>
        <source>Wrinkle amplitude (mm)</source>
        <translation>起皱幅度（mm）</translation>
    </message>
    <message>
        <source>Wrinkle sharpness</source>
        <translation>起皱锐度</translation>
    </message>
    <message>
        <source>Pill height (mm)</source>
        <translation>毛球高度（mm）</translation>
    </message>
    <message>
        <source>Histograms</source>
        <translation>直方图</translation>
    </message>
    <message>
        <source>No result is shown.</source>
        <translation>当前未显示任何结果。</translation>
    </message>
    <message>
        <source>An override needs a reason.</source>
        <translation>人工修正必须填写原因。</translation>
    </message>
    <message>
        <source>This result has no %1 grade.</source>
        <translation>此结果没有 %1 等级。</translation>
    </message>
    <message>
        <source>Override not saved</source>
        <translation>人工修正未保存</translation>
    </message>
    <message>
        <source>Export PDF report</source>
        <translation>导出 PDF 报告</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>导出 CSV</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
    <message>
        <source>Specimen %1 in 3D</source>
        <translation>试样 %1 三维视图</translation>
    </message>
    <message>
        <source>Cannot open in 3D</source>
        <translation>无法以三维方式打开</translation>
    </message>
    <message>
        <source>Export PDF...</source>
        <translation>导出 PDF…</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>导出 CSV…</translation>
    </message>
    <message>
        <source>Open in 3D...</source>
        <translation>以三维方式打开…</translation>
    </message>
    <message>
        <source>Feature</source>
        <translation>特征</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>值</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::SettingsDialog</name>
    <message>
        <source>Data folder</source>
        <translation>数据文件夹</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <source>General</source>
        <translation>常规</translation>
    </message>
    <message>
        <source>Jobs</source>
        <translation>任务</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>语言(&amp;L)：</translation>
    </message>
    <message>
        <source>La&amp;b name:</source>
        <translation>实验室名称(&amp;B)：</translation>
    </message>
    <message>
        <source>&amp;Data folder:</source>
        <translation>数据文件夹(&amp;D)：</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Log le&amp;vel:</source>
        <translation>日志级别(&amp;V)：</translation>
    </message>
    <message>
        <source>Debug</source>
        <translation>调试</translation>
    </message>
    <message>
        <source>Info</source>
        <translation>信息</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>错误</translation>
    </message>
    <message>
        <source>Changes to the job queue take effect the next time FabricQA starts.</source>
        <translation>任务队列的更改将在下次启动 FabricQA 时生效。</translation>
    </message>
    <message>
        <source>Restore &amp;Defaults</source>
        <translation>恢复默认值(&amp;D)</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>确定</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>shown in the title bar</source>
        <translation>显示在标题栏中</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::WelcomePanel</name>
    <message>
        <source>%1 running, %2 queued, %3 done, %4 failed, %5 cancelled</source>
        <translation>运行中 %1，排队中 %2，已完成 %3，失败 %4，已取消 %5</translation>
    </message>
    <message>
        <source>FabricQA %1</source>
        <translation>FabricQA %1</translation>
    </message>
    <message>
        <source>3D fabric wrinkle and pilling grading workstation.</source>
        <translation>织物起皱与起球三维评级工作站。</translation>
    </message>
    <message>
        <source>Lab:</source>
        <translation>实验室：</translation>
    </message>
    <message>
        <source>(not set; see Tools &gt; Settings)</source>
        <translation>（未设置；请见 工具 &gt; 设置）</translation>
    </message>
    <message>
        <source>Data folder:</source>
        <translation>数据文件夹：</translation>
    </message>
    <message>
        <source>Log file:</source>
        <translation>日志文件：</translation>
    </message>
    <message>
        <source>Settings file:</source>
        <translation>设置文件：</translation>
    </message>
    <message>
        <source>Resources:</source>
        <translation>资源：</translation>
    </message>
    <message>
        <source>Jobs:</source>
        <translation>任务：</translation>
    </message>
    <message>
        <source>Run &amp;Self-test</source>
        <translation>运行自检(&amp;S)</translation>
    </message>
    <message>
        <source>Open &amp;Data Folder</source>
        <translation>打开数据文件夹(&amp;D)</translation>
    </message>
    <message>
        <source>Libraries: %1</source>
        <translation>库：%1</translation>
    </message>
</context>
</TS>
