// The page's words in English and Chinese. Elements carry data-i18n="key"; code asks t("key").
const WORDS = {
  en: {
    handle_help: "Drag: flexion left and right, abduction up and down", up: "up",
    design_3d_help: "Click a segment of the athlete to pick its joint; drag the ring at the joint to rotate it; drag a keyframe's mark on the timeline to retime it.",
    tab_capture: "Capture & export", capture_beside: "Capture beside its move", import_bvh: "Import a motion capture (BVH)",
    import_help: "Drop a .bvh file on the page or pick one. Its skeleton is mapped by joint names (CMU, Mixamo, Salto's own); keyframes are suggested at the root's turning points and where the interpolation strays from the capture.",
    keyframe_frames: "Keyframes at frames", capture_here: "Toggle the frame at the playhead", capture_apply: "Make the move",
    capture_suggest: "Suggest keyframes", joint_map: "Joint map",
    joint_map_help: "JSON from our segment names to the file's joint names, over the built-in names, e.g. {\"thigh_l\": \"LThigh\"}.",
    export: "Export", fps: "Frames per second", export_bvh: "Motion on show as BVH", export_move: "Move as JSON",
    file_too_large: "the file is larger than 200 MB", imported: "Imported", capture_none: "import a BVH file first",
    frames_whole: "keyframe frames are whole numbers from 0", importing: "importing…", frames: "frames", unit: "unit",
    fit_error: "worst joint deviation from the capture", ballistic_rms: "centre of mass off its ballistic arc (RMS)",
    fps_range: "frames per second must be from 1 to 1000", exporting_optimised: "exporting the optimised motion…",
    move: "Move", model: "Model", model_paper: "Paper (Newton as objective)", model_classic: "Classic (Newton as constraint)",
    optimize: "Optimise", cancel: "Cancel", share: "Copy share link", side: "Side", front: "Front", top: "Top",
    interpolated: "Interpolated", optimised: "Optimised", side_by_side: "Side by side", loop: "Loop",
    tab_numbers: "Numbers", tab_forces: "Forces", tab_body: "Body", tab_takeoff: "Take-off",
    objective_per_iteration: "Objective per iteration", keyframe_times: "Keyframe times before and after (Fig. 9)",
    root_force: "Root force (Fig. 4)", root_moment: "Root moment (Fig. 5)", joint_loads: "Joint force and moment (Fig. 8)",
    export_csv: "Export plotted data (CSV)", preset_paper: "Paper's table", preset_thigh: "Thigh +50%",
    height: "Height (m)", mass: "Mass (kg)", scale: "Scale body", total_mass: "Total mass", stature: "stature",
    segment: "Segment", mass_kg: "Mass kg", length_m: "Length m",
    takeoff_help: "Centre of mass at take-off (m, m/s; y up). Changing it changes the move's flight.",
    flight_time: "Flight time (s)", peak_height: "Peak height of the centre of mass", landing_height: "at landing",
    apply: "Apply", footer: "Method: keyframe times as variables, Newton's law as the objective (2008).",
    keyframes: "keyframes", objective: "Objective (∫|root wrench|²)", mean_wrench: "Mean root wrench",
    before: "before", after: "after", iterations: "Iterations", seconds: "Seconds", max_violation: "Max violation",
    variables: "Variables", constraints: "Constraints", status: "Status", flight: "Flight time",
    optimising: "Optimising", iteration: "iteration", cancelled: "Optimisation cancelled.", copied: "Share link copied to the clipboard.",
    link_error: "Could not open the link", default_state: "showing the default state instead.",
    worker_restarted: "The page restarted its computation worker.", first_frame: "first frame after",
    force_n: "force (N)", moment_nm: "moment (N·m)", time_s: "time (s)", keyframe: "keyframe", body_b: "body B",
    renderer_failed: "Drawing is not available in this browser",
    tab_design: "Design", design_help: "Edit the keyframes: the motion and its forces follow each change.",
    kf_add: "Add after", kf_dup: "Duplicate", kf_del: "Delete", undo: "Undo", redo: "Redo", joint: "Joint",
    saved_designs: "Saved designs", save: "Save", open: "Open", name: "name",
    flexion: "Flexion", abduction: "Abduction", rotation: "Rotation", somersault: "Somersault", tilt: "Tilt", twist: "Twist",
    ends_fixed: "The first keyframe is the take-off and the last the landing: change the flight time under Take-off.",
    angle_number: "An angle must be a number (degrees).", time_number: "A time must be a number (s).",
    after_last: "The last keyframe is the landing: add keyframes before it.", two_keyframes: "A move needs at least two keyframes.",
    name_needed: "Give the design a name first.", edited: "edited",
    a_and_b: "Bodies A and B", compare_title: "Compare with body B (paper section 6.1)", compare_thigh: "B = thigh +50%",
    compare_copy: "B = this body", compare_clear: "No body B", body_a: "A", body_b_short: "B",
    compare_none: "No body B: the plots show body A only.", compare_set: "Body B", mean_force: "mean force", mean_moment: "mean moment",
  },
  zh: {
    handle_help: "拖动：左右为屈伸，上下为外展内收", up: "向上轴",
    design_3d_help: "点击运动员的环节选择其关节；拖动关节处的圆环旋转它；在时间轴上拖动关键帧标记改变其时间。",
    tab_capture: "动作捕捉与导出", capture_beside: "捕捉数据与其动作并排", import_bvh: "导入动作捕捉（BVH）",
    import_help: "把 .bvh 文件拖到页面上或选择文件。骨架按关节名映射（CMU、Mixamo、Salto 自身）；关键帧建议取在根节点转动的极值处和插值偏离捕捉数据之处。",
    keyframe_frames: "关键帧所在帧", capture_here: "切换播放头所在帧", capture_apply: "生成动作",
    capture_suggest: "建议关键帧", joint_map: "关节映射",
    joint_map_help: "JSON：从本模型的环节名到文件中的关节名，覆盖内置名称，例如 {\"thigh_l\": \"LThigh\"}。",
    export: "导出", fps: "每秒帧数", export_bvh: "当前运动导出为 BVH", export_move: "动作导出为 JSON",
    file_too_large: "文件超过 200 MB", imported: "导入", capture_none: "请先导入 BVH 文件",
    frames_whole: "关键帧帧号须为从 0 起的整数", importing: "导入中…", frames: "帧", unit: "单位",
    fit_error: "关节与捕捉数据的最大偏差", ballistic_rms: "质心偏离抛物线（均方根）",
    fps_range: "每秒帧数须在 1 到 1000 之间", exporting_optimised: "正在导出优化后的运动…",
    move: "动作", model: "模型", model_paper: "论文模型（牛顿定律作目标）", model_classic: "经典模型（牛顿定律作约束）",
    optimize: "优化", cancel: "取消", share: "复制分享链接", side: "侧视", front: "正视", top: "俯视",
    interpolated: "关键帧插值", optimised: "优化后", side_by_side: "并排", loop: "循环",
    tab_numbers: "数据", tab_forces: "受力", tab_body: "人体参数", tab_takeoff: "起跳",
    objective_per_iteration: "每次迭代的目标函数", keyframe_times: "优化前后的关键帧时间（图9）",
    root_force: "根节点力（图4）", root_moment: "根节点力矩（图5）", joint_loads: "关节力与力矩（图8）",
    export_csv: "导出绘图数据（CSV）", preset_paper: "论文参数表", preset_thigh: "大腿 +50%",
    height: "身高（米）", mass: "体重（千克）", scale: "缩放人体", total_mass: "总质量", stature: "身高",
    segment: "环节", mass_kg: "质量 kg", length_m: "长度 m",
    takeoff_help: "起跳时的质心位置与速度（米、米/秒；y 向上）。修改后动作的腾空随之改变。",
    flight_time: "腾空时间（秒）", peak_height: "质心最高点", landing_height: "落地时",
    apply: "应用", footer: "方法：关键帧时间作为变量，牛顿定律作为目标函数（2008）。",
    keyframes: "个关键帧", objective: "目标函数（∫|根节点广义力|²）", mean_wrench: "根节点平均广义力",
    before: "优化前", after: "优化后", iterations: "迭代次数", seconds: "用时（秒）", max_violation: "最大约束违反",
    variables: "变量数", constraints: "约束数", status: "状态", flight: "腾空时间",
    optimising: "正在优化", iteration: "迭代", cancelled: "已取消优化。", copied: "分享链接已复制。",
    link_error: "无法打开该链接", default_state: "已显示默认状态。",
    worker_restarted: "页面已重启计算线程。", first_frame: "首帧用时",
    force_n: "力（牛）", moment_nm: "力矩（牛·米）", time_s: "时间（秒）", keyframe: "关键帧", body_b: "人体 B",
    renderer_failed: "此浏览器无法绘图",
    tab_design: "动作设计", design_help: "编辑关键帧：运动与受力随每次修改更新。",
    kf_add: "在后面添加", kf_dup: "复制", kf_del: "删除", undo: "撤销", redo: "重做", joint: "关节",
    saved_designs: "已保存的设计", save: "保存", open: "打开", name: "名称",
    flexion: "屈/伸", abduction: "外展/内收", rotation: "旋转", somersault: "空翻", tilt: "侧倾", twist: "转体",
    ends_fixed: "第一个关键帧是起跳，最后一个是落地：请在“起跳”中修改腾空时间。",
    angle_number: "角度必须是数字（度）。", time_number: "时间必须是数字（秒）。",
    after_last: "最后一个关键帧是落地：请在它之前添加关键帧。", two_keyframes: "一个动作至少需要两个关键帧。",
    name_needed: "请先为设计命名。", edited: "已编辑",
    a_and_b: "人体 A 与 B", compare_title: "与人体 B 比较（论文 6.1 节）", compare_thigh: "B = 大腿 +50%",
    compare_copy: "B = 当前人体", compare_clear: "不比较", body_a: "A", body_b_short: "B",
    compare_none: "未设人体 B：图中只有人体 A。", compare_set: "人体 B", mean_force: "平均力", mean_moment: "平均力矩",
  },
};

let lang = "en";

export function t(key) {
  return WORDS[lang][key] ?? WORDS.en[key] ?? key;
}

export function language() {
  return lang;
}

export function setLanguage(next) {
  lang = WORDS[next] ? next : "en";
  document.documentElement.lang = lang === "zh" ? "zh-CN" : "en";
  for (const el of document.querySelectorAll("[data-i18n]")) el.textContent = t(el.dataset.i18n);
  for (const el of document.querySelectorAll("[data-i18n-placeholder]")) el.placeholder = t(el.dataset.i18nPlaceholder);
  for (const el of document.querySelectorAll("[data-i18n-title]")) el.title = t(el.dataset.i18nTitle);
}
