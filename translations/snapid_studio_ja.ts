<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja" sourcelanguage="en">
<context>
    <name>CoreMessage</name>
    <message>
        <source>safety envelope: %1: %2</source>
        <translation>安全エンベロープ: %1: %2</translation>
    </message>
    <message>
        <source>%1 is %2 %3, the limit is %4 %5</source>
        <translation>%1 は %2 %3 で、制限値は %4 %5 です</translation>
    </message>
    <message>
        <source>target x from the nominal start pose</source>
        <translation>公称開始姿勢からの目標 x</translation>
    </message>
    <message>
        <source>target y from the nominal start pose</source>
        <translation>公称開始姿勢からの目標 y</translation>
    </message>
    <message>
        <source>target height above the start pose</source>
        <translation>開始姿勢より上の目標高さ</translation>
    </message>
    <message>
        <source>target depth below the start pose</source>
        <translation>開始姿勢より下の目標深さ</translation>
    </message>
    <message>
        <source>target rotation from the nominal orientation</source>
        <translation>公称姿勢からの目標回転</translation>
    </message>
    <message>
        <source>linear speed of a move below the start height</source>
        <translation>開始高さより下での移動の直線速度</translation>
    </message>
    <message>
        <source>linear speed</source>
        <translation>直線速度</translation>
    </message>
    <message>
        <source>linear acceleration</source>
        <translation>直線加速度</translation>
    </message>
    <message>
        <source>angular speed</source>
        <translation>角速度</translation>
    </message>
    <message>
        <source>angular acceleration</source>
        <translation>角加速度</translation>
    </message>
    <message>
        <source>the move&apos;s pose is not finite</source>
        <translation>移動先の姿勢が有限の値ではありません</translation>
    </message>
    <message>
        <source>the recovery step &apos;%1&apos;: %2</source>
        <translation>回復動作のステップ「%1」: %2</translation>
    </message>
    <message>
        <source>the recovery asks for %1 retries, the limit is %2</source>
        <translation>回復動作が %1 回の再試行を求めていますが、上限は %2 回です</translation>
    </message>
    <message>
        <source>%1 (recovery refused)</source>
        <translation>%1（回復動作を拒否）</translation>
    </message>
    <message>
        <source>%1 (recovery step refused)</source>
        <translation>%1（回復動作のステップを拒否）</translation>
    </message>
    <message>
        <source>safety stop: %1</source>
        <translation>安全停止: %1</translation>
    </message>
    <message>
        <source>%1 (stopped: needs the user to acknowledge before the arm moves again)</source>
        <translation>%1（停止中: アームを再び動かす前にユーザーの確認が必要です）</translation>
    </message>
    <message>
        <source>abortForce_N: |F| reached %1 N, the limit is %2 N during %3</source>
        <translation>中断する力 |F|: %3 中に |F| が %1 N に達しました（制限値 %2 N）</translation>
    </message>
    <message>
        <source>abortTorque_Nm: |T| reached %1 N m, the limit is %2 N m during %3</source>
        <translation>中断するトルク |T|: %3 中に |T| が %1 N m に達しました（制限値 %2 N m）</translation>
    </message>
    <message>
        <source>%1: a channel reads its full range (the sensor is overloaded) during %2</source>
        <translation>%1: %2 中にチャンネルが測定範囲の上限に達しました（センサの過負荷）</translation>
    </message>
    <message>
        <source>watchdogTimeout_ms: %1: the newest sample is %2 ms old, the limit is %3 ms (%4 %5)</source>
        <translation>センサのウォッチドッグ: %1: 最新のサンプルは %2 ms 前のもので、制限値は %3 ms です（%5 %4）</translation>
    </message>
    <message>
        <source>%1; backed off %2 mm</source>
        <translation>%1。%2 mm 退避しました</translation>
    </message>
    <message>
        <source>%1; no back-off: %2</source>
        <translation>%1。退避しません: %2</translation>
    </message>
    <message>
        <source>%1; the back-off move failed: %2</source>
        <translation>%1。退避の移動に失敗しました: %2</translation>
    </message>
    <message>
        <source>new part in the gripper</source>
        <translation>グリッパに新しい部品</translation>
    </message>
    <message>
        <source>assembly motion stopped at t_span %1 s, %2 mm in</source>
        <translation>嵌合動作を t_span %1 秒で停止、挿入深さ %2 mm</translation>
    </message>
    <message>
        <source>insert again, stopped at t_span %1 s, %2 mm in</source>
        <translation>再挿入し t_span %1 秒で停止、挿入深さ %2 mm</translation>
    </message>
    <message>
        <source>assembly tree: state %1 (certain)</source>
        <translation>嵌合の決定木: 状態 %1（確か）</translation>
    </message>
    <message>
        <source>assembly tree: state %1 (uncertain)</source>
        <translation>嵌合の決定木: 状態 %1（不確か）</translation>
    </message>
    <message>
        <source>probing: +x tree state %1, -x tree state %2</source>
        <translation>探り動作: +x の決定木は状態 %1、-x の決定木は状態 %2</translation>
    </message>
    <message>
        <source>identified state %1</source>
        <translation>同定した状態 %1</translation>
    </message>
    <message>
        <source>identified state %1 after probing</source>
        <translation>探り動作の後に同定した状態 %1</translation>
    </message>
    <message>
        <source>identified state %1 (uncertain, no probing model)</source>
        <translation>同定した状態 %1（不確か、探り動作のモデルなし）</translation>
    </message>
    <message>
        <source>with the earlier attempts: state %1</source>
        <translation>これまでの試みと合わせて: 状態 %1</translation>
    </message>
    <message>
        <source>not seated after continuing the insertion</source>
        <translation>挿入を続けてもはまっていない</translation>
    </message>
    <message>
        <source>not seated: no retries left</source>
        <translation>はまっていない: 再試行の残りなし</translation>
    </message>
    <message>
        <source>phase %1, node %2</source>
        <translation>フェーズ %1、ノード %2</translation>
    </message>
    <message>
        <source>%1: %2 trials: leave-one-out instead of %3 folds</source>
        <translation>%1: %2 試行: %3 分割の代わりに一つ抜き交差検証</translation>
    </message>
    <message>
        <source>%1: %2 trials: %3 folds instead of %4</source>
        <translation>%1: %2 試行: %4 分割の代わりに %3 分割</translation>
    </message>
    <message>
        <source>%1: %2 trials: %3 fPCA score instead of %4</source>
        <translation>%1: %2 試行: fPCA スコア %4 個の代わりに %3 個</translation>
    </message>
    <message>
        <source>%1: %2 trials: %3 fPCA scores instead of %4</source>
        <translation>%1: %2 試行: fPCA スコア %4 個の代わりに %3 個</translation>
    </message>
    <message>
        <source>%1: %2 trial(s) are too few to cross-validate a split: a leaf of state %3; state(s) %4 cannot be identified by this tree</source>
        <translation>%1: %2 試行では分岐を交差検証するには少なすぎます: 状態 %3 の葉にします。状態 %4 はこの決定木では同定できません</translation>
    </message>
    <message>
        <source>%1: %2 trial(s) are too few to cross-validate a split</source>
        <translation>%1: %2 試行では分岐を交差検証するには少なすぎます</translation>
    </message>
    <message>
        <source>%1: only %2 trials left to fit %3 fPCA components; collect more trials of its states</source>
        <translation>%1: %3 個の fPCA 成分の当てはめに残る試行が %2 件しかありません。これらの状態の試行をさらに収集してください</translation>
    </message>
    <message>
        <source>phase %1: edited after the self-calibration: its calibration and the chosen rule&apos;s out-of-fold figures describe the tree before the edit (kept, not refitted); retrain to self-calibrate again</source>
        <translation>フェーズ %1: 自己較正の後に編集されました。その較正と選ばれたルールのアウトオブフォールドの数値は編集前の決定木のものです（保持し、再推定していません）。再学習すると再び自己較正します</translation>
    </message>
    <message>
        <source>phase %1: no held-out estimate (the out-of-fold trees could not be trained)</source>
        <translation>フェーズ %1: ホールドアウト推定なし（アウトオブフォールドの決定木を学習できませんでした）</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>キャンセルされました</translation>
    </message>
    <message>
        <source>no labelled trial was validated (%1)</source>
        <translation>ラベル付きの試行が 1 件も検証されませんでした（%1）</translation>
    </message>
    <message>
        <source>validation success %1 (%2) is below the minimum %3</source>
        <translation>検証成功率 %1（%2）が最低値 %3 を下回っています</translation>
    </message>
    <message>
        <source>%1: eq. (1) accuracy %2 is below the node floor %3</source>
        <translation>%1: 式 (1) の精度 %2 がノードの下限 %3 を下回っています</translation>
    </message>
    <message>
        <source>%1:%2: %3</source>
        <translation>%1:%2: %3</translation>
    </message>
    <message>
        <source>the file is UTF-16; save it as UTF-8</source>
        <translation>ファイルが UTF-16 です。UTF-8 で保存してください</translation>
    </message>
    <message>
        <source>blank line followed by more data on line %1 (only trailing blank lines are allowed)</source>
        <translation>空行の後の %1 行目にさらにデータがあります（空行はファイルの末尾にのみ置けます）</translation>
    </message>
    <message>
        <source>expected the header line &quot;%1&quot;, got %2</source>
        <translation>ヘッダ行 &quot;%1&quot; が必要ですが、%2 でした</translation>
    </message>
    <message>
        <source>no header line &quot;%1&quot; (the file has no data)</source>
        <translation>ヘッダ行 &quot;%1&quot; がありません（ファイルにデータがありません）</translation>
    </message>
    <message>
        <source>expected %1 columns, got %2</source>
        <translation>%1 列が必要ですが、%2 列でした</translation>
    </message>
    <message>
        <source>t = %1 is not greater than t = %2 on line %3 (t must be strictly increasing)</source>
        <translation>t = %1 が %3 行目の t = %2 より大きくありません（t は狭義単調増加である必要があります）</translation>
    </message>
    <message>
        <source>no samples after the header line</source>
        <translation>ヘッダ行の後にサンプルがありません</translation>
    </message>
    <message>
        <source>%1: cannot open: %2</source>
        <translation>%1: 開けません: %2</translation>
    </message>
    <message>
        <source>%1-fold cross-validation</source>
        <translation>%1 分割交差検証</translation>
    </message>
    <message>
        <source>validation dataset &apos;%1&apos;</source>
        <translation>検証データセット「%1」</translation>
    </message>
    <message>
        <source>never probe (assembly only)</source>
        <translation>探り動作をしない（嵌合のみ）</translation>
    </message>
    <message>
        <source>probe when P(assembly leaf) &lt; %1, policy %2</source>
        <translation>P(嵌合の葉) &lt; %1 のとき探り動作、方針 %2</translation>
    </message>
    <message>
        <source>probe when |score| &lt;= %1 or accuracy &lt;= %2, policy %3</source>
        <translation>|スコア| &lt;= %1 または精度 &lt;= %2 のとき探り動作、方針 %3</translation>
    </message>
    <message>
        <source>not self-calibrated (the paper&apos;s fixed rule applies): %1</source>
        <translation>自己較正なし（論文の固定ルールを使用）: %1</translation>
    </message>
    <message>
        <source>phase %1: edited after the self-calibration: its calibration and the chosen rule&apos;s out-of-fold figures describe the tree before the edit (kept, not refitted: %2); retrain to self-calibrate again</source>
        <translation>フェーズ %1: 自己較正の後に編集されました。その較正と選ばれたルールのアウトオブフォールドの数値は編集前の決定木のものです（保持し、再推定していません: %2）。再学習すると再び自己較正します</translation>
    </message>
    <message>
        <source>the model&apos;s training data are not loaded</source>
        <translation>モデルの学習データが読み込まれていません</translation>
    </message>
    <message>
        <source>dataset &apos;%1&apos; (%2 labelled %3 trials) is not the %4 trials the %5 tree was trained on</source>
        <translation>データセット「%1」（ラベル付きの %3 試行 %2 件）は、%5 の決定木を学習した %4 試行ではありません</translation>
    </message>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1: %2: %3</translation>
    </message>
    <message>
        <source>missing</source>
        <translation>ありません</translation>
    </message>
    <message>
        <source>missing (expected %1)</source>
        <translation>ありません（%1 が必要です）</translation>
    </message>
    <message>
        <source>not a known field (misspelt?)</source>
        <translation>不明なフィールドです（綴りの誤り？）</translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation>オブジェクトが必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected an array, got %1</source>
        <translation>配列が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected a number, got %1</source>
        <translation>数値が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected a finite number, got %1</source>
        <translation>有限の数値が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected a string, got %1</source>
        <translation>文字列が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected an integer, got %1</source>
        <translation>整数が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected an integer in %1, got %2</source>
        <translation>%1 の整数が必要ですが、%2 でした</translation>
    </message>
    <message>
        <source>expected an integer &gt;= %1, got %2</source>
        <translation>%1 以上の整数が必要ですが、%2 でした</translation>
    </message>
    <message>
        <source>expected true or false, got %1</source>
        <translation>true または false が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected a number &gt; %1, got %2</source>
        <translation>%1 より大きい数値が必要ですが、%2 でした</translation>
    </message>
    <message>
        <source>expected a number &gt;= %1, got %2</source>
        <translation>%1 以上の数値が必要ですが、%2 でした</translation>
    </message>
    <message>
        <source>expected a number in [0, 1], got %1</source>
        <translation>[0, 1] の数値が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>integer %1 is out of range</source>
        <translation>整数 %1 は範囲外です</translation>
    </message>
    <message>
        <source>expected &quot;%1&quot;, got %2</source>
        <translation>「%1」が必要ですが、%2 でした</translation>
    </message>
    <message>
        <source>only version %1 is known, got %2</source>
        <translation>既知の版は %1 だけですが、%2 でした</translation>
    </message>
    <message>
        <source>phase %1: edited after the self-calibration: recalibrated on %2 out-of-fold trees of the edited tree (the splits chosen by hand kept, the rest grown on the other folds), the identification rule kept (not worse than the assembly alone on them)</source>
        <translation>フェーズ %1: 自己較正の後に編集されました。編集した決定木の %2 個のアウトオブフォールド木で再較正しました（手で選んだ分割は保持し、残りは他のフォールドで成長）。識別ルールは保持しました（それらの上で組立のみより悪くありません）</translation>
    </message>
    <message>
        <source>expected %1 %2, got %3</source>
        <translation>%2 が %1 個必要ですが、%3 個でした</translation>
    </message>
    <message>
        <source>expected %1 %2 (%3), got %4</source>
        <translation>%2 が %1 個必要ですが（%3）、%4 個でした</translation>
    </message>
    <message>
        <source>numbers</source>
        <translation>数値</translation>
    </message>
    <message>
        <source>arrays</source>
        <translation>配列</translation>
    </message>
    <message>
        <source>integers</source>
        <translation>整数</translation>
    </message>
    <message>
        <source>entries</source>
        <translation>要素</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>数値</translation>
    </message>
    <message>
        <source>an integer</source>
        <translation>整数</translation>
    </message>
    <message>
        <source>a trial id</source>
        <translation>試行 ID</translation>
    </message>
    <message>
        <source>an object of phase files</source>
        <translation>フェーズファイルのオブジェクト</translation>
    </message>
    <message>
        <source>an array of trials</source>
        <translation>試行の配列</translation>
    </message>
    <message>
        <source>a number in %1</source>
        <translation>%1 の範囲の数値</translation>
    </message>
    <message>
        <source>an integer in %1</source>
        <translation>%1 の範囲の整数</translation>
    </message>
    <message>
        <source>an integer in %1..%2</source>
        <translation>%1..%2 の整数</translation>
    </message>
    <message>
        <source>a number %1</source>
        <translation>%1 の数値</translation>
    </message>
    <message>
        <source>an integer %1</source>
        <translation>%1 の整数</translation>
    </message>
    <message>
        <source>expected %1, got %2</source>
        <translation>%1 が必要ですが、%2 でした</translation>
    </message>
    <message>
        <source>expected one of %1, got &quot;%2&quot;</source>
        <translation>%1 のいずれかが必要ですが、&quot;%2&quot; でした</translation>
    </message>
    <message>
        <source>must be in %1 (%2), got %3</source>
        <translation>%1 の範囲でなければなりません（%2）。値は %3 です</translation>
    </message>
    <message>
        <source>must not be empty</source>
        <translation>空にはできません</translation>
    </message>
    <message>
        <source>must be &gt; 0</source>
        <translation>0 より大きくなければなりません</translation>
    </message>
    <message>
        <source>must be &gt;= 0</source>
        <translation>0 以上でなければなりません</translation>
    </message>
    <message>
        <source>must be &gt; 0 (got %1)</source>
        <translation>0 より大きくなければなりません（値は %1）</translation>
    </message>
    <message>
        <source>must be &gt;= 0 (got %1)</source>
        <translation>0 以上でなければなりません（値は %1）</translation>
    </message>
    <message>
        <source>must be in (%1, %2) (got %3)</source>
        <translation>(%1, %2) の範囲でなければなりません（値は %3）</translation>
    </message>
    <message>
        <source>expected &quot;%1&quot;</source>
        <translation>&quot;%1&quot; が必要です</translation>
    </message>
    <message>
        <source>must be &quot;%1&quot;</source>
        <translation>&quot;%1&quot; でなければなりません</translation>
    </message>
    <message>
        <source>must be %1</source>
        <translation>%1 でなければなりません</translation>
    </message>
    <message>
        <source>version %1 is not supported (this SnapID reads version %2)</source>
        <translation>バージョン %1 には対応していません（この SnapID が読めるのはバージョン %2 です）</translation>
    </message>
    <message>
        <source>expected a trial id ([A-Za-z0-9_.-]+)</source>
        <translation>試行 ID（[A-Za-z0-9_.-]+）が必要です</translation>
    </message>
    <message>
        <source>expected a trial id ([A-Za-z0-9_.-]+), got &quot;%1&quot;</source>
        <translation>試行 ID（[A-Za-z0-9_.-]+）が必要ですが、&quot;%1&quot; でした</translation>
    </message>
    <message>
        <source>expected at least one value</source>
        <translation>値が 1 つ以上必要です</translation>
    </message>
    <message>
        <source>not a field of schema %1 (a phase&apos;s t_span is settings.%2)</source>
        <translation>スキーマ %1 のフィールドではありません（フェーズの t_span は settings.%2 にあります）</translation>
    </message>
    <message>
        <source>%1 disagrees with settings.%2 %3 (the copies of t_span in a model must agree)</source>
        <translation>%1 は settings.%2 の %3 と一致しません（モデル内の t_span の写しは一致しなければなりません）</translation>
    </message>
    <message>
        <source>expected at least one state</source>
        <translation>状態が 1 つ以上必要です</translation>
    </message>
    <message>
        <source>%1 is not a state (1..%2)</source>
        <translation>%1 は状態ではありません（1..%2）</translation>
    </message>
    <message>
        <source>states must be ascending without repeats, got %1 after %2</source>
        <translation>状態は重複なしの昇順でなければなりませんが、%2 の後に %1 がありました</translation>
    </message>
    <message>
        <source>state %1 is not one of the node&apos;s states %2</source>
        <translation>状態 %1 はノードの状態 %2 に含まれません</translation>
    </message>
    <message>
        <source>expected the phase&apos;s grid spacing 1 / rate_hz = %1, got %2</source>
        <translation>フェーズのグリッド間隔 1 / rate_hz = %1 が必要ですが、%2 でした</translation>
    </message>
    <message>
        <source>the phase grid has %1 points</source>
        <translation>フェーズのグリッドは %1 点です</translation>
    </message>
    <message>
        <source>p = %1 eigenvalues</source>
        <translation>固有値は p = %1 個</translation>
    </message>
    <message>
        <source>the node&apos;s fPCA keeps p = %1 scores</source>
        <translation>ノードの fPCA は p = %1 個のスコアを保持します</translation>
    </message>
    <message>
        <source>%1 support vectors</source>
        <translation>サポートベクトル %1 個</translation>
    </message>
    <message>
        <source>one per component Fx Fy Fz Tx Ty Tz, each an fPCA or null</source>
        <translation>成分 Fx Fy Fz Tx Ty Tz ごとに 1 つ、それぞれ fPCA または null</translation>
    </message>
    <message>
        <source>expected at least one eigenvalue (p &gt;= 1)</source>
        <translation>固有値が 1 つ以上必要です（p &gt;= 1）</translation>
    </message>
    <message>
        <source>an eigenvalue (a variance) must be &gt;= 0, got %1</source>
        <translation>固有値（分散）は 0 以上でなければなりませんが、%1 でした</translation>
    </message>
    <message>
        <source>a scale must be &gt; 0, got %1</source>
        <translation>スケールは 0 より大きくなければなりませんが、%1 でした</translation>
    </message>
    <message>
        <source>training row %1 appears twice</source>
        <translation>学習行 %1 が 2 回現れます</translation>
    </message>
    <message>
        <source>expected a trial id, got an empty string</source>
        <translation>試行 ID が必要ですが、空文字列でした</translation>
    </message>
    <message>
        <source>trial &quot;%1&quot; appears twice</source>
        <translation>試行 &quot;%1&quot; が 2 回現れます</translation>
    </message>
    <message>
        <source>a split needs states on both sides, got all of %1</source>
        <translation>分岐には両側に状態が必要ですが、%1 がすべて片側にあります</translation>
    </message>
    <message>
        <source>expected %1 (ids equal the node&apos;s index), got %2</source>
        <translation>%1 が必要ですが（ID はノードの番号と等しい）、%2 でした</translation>
    </message>
    <message>
        <source>a leaf (one state) has no %1</source>
        <translation>葉（状態が 1 つ）には %1 はありません</translation>
    </message>
    <message>
        <source>expected &quot;%1&quot; for component %2, got &quot;%3&quot;</source>
        <translation>成分 %2 には &quot;%1&quot; が必要ですが、&quot;%3&quot; でした</translation>
    </message>
    <message>
        <source>state %1 is also in positive_states</source>
        <translation>状態 %1 は positive_states にも含まれています</translation>
    </message>
    <message>
        <source>positive_states %1 and negative_states %2 do not cover the node&apos;s states %3</source>
        <translation>positive_states %1 と negative_states %2 はノードの状態 %3 を覆っていません</translation>
    </message>
    <message>
        <source>null, but the phase has no global fPCA for component %1 (%2)</source>
        <translation>null ですが、このフェーズには成分 %1（%2）の全体 fPCA がありません</translation>
    </message>
    <message>
        <source>expected -1 for the root (node 0), got %1</source>
        <translation>根（ノード 0）には -1 が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected an earlier node id (0..%1), got %2</source>
        <translation>前のノード ID（0..%1）が必要ですが、%2 でした</translation>
    </message>
    <message>
        <source>node %1 does not have this node (%2) as a child</source>
        <translation>ノード %1 はこのノード（%2）を子に持っていません</translation>
    </message>
    <message>
        <source>expected a later node id (%1..%2), got %3</source>
        <translation>後のノード ID（%1..%2）が必要ですが、%3 でした</translation>
    </message>
    <message>
        <source>node %1 holds states %2, not %3 %4</source>
        <translation>ノード %1 の状態は %2 で、%3 %4 ではありません</translation>
    </message>
    <message>
        <source>node %1 names parent %2, not this node (%3)</source>
        <translation>ノード %1 の親は %2 で、このノード（%3）ではありません</translation>
    </message>
    <message>
        <source>expected a number in [0, 1), got 1</source>
        <translation>[0, 1) の範囲の数値が必要ですが、1 でした</translation>
    </message>
    <message>
        <source>expected at most trials = %1, got %2</source>
        <translation>最大で trials = %1 ですが、%2 でした</translation>
    </message>
    <message>
        <source>unknown policy &quot;%1&quot; (expected weakest-node-accuracy, weakest-node-score or fused)</source>
        <translation>不明な方針 &quot;%1&quot;（weakest-node-accuracy、weakest-node-score、fused のいずれか）</translation>
    </message>
    <message>
        <source>unknown phase &quot;%1&quot; (expected assembly, probe_px or probe_nx)</source>
        <translation>不明なフェーズ &quot;%1&quot;（assembly、probe_px、probe_nx のいずれか）</translation>
    </message>
    <message>
        <source>t_span_s * rate_hz = %1 grid intervals is implausibly many</source>
        <translation>t_span_s * rate_hz = %1 のグリッド区間は多すぎます</translation>
    </message>
    <message>
        <source>expected at least one node (the root)</source>
        <translation>ノードが 1 つ以上必要です（根）</translation>
    </message>
    <message>
        <source>only the assembly phase carries the identification rules</source>
        <translation>識別規則を持つのは嵌合フェーズだけです</translation>
    </message>
    <message>
        <source>expected false or an object</source>
        <translation>false またはオブジェクトが必要です</translation>
    </message>
    <message>
        <source>expected a SHA-256 digest (64 lower-case hex digits) or &quot;&quot;, got &quot;%1&quot;</source>
        <translation>SHA-256 ダイジェスト（小文字の 16 進数 64 桁）または &quot;&quot; が必要ですが、&quot;%1&quot; でした</translation>
    </message>
    <message>
        <source>schema %1 is newer than schema %2, the newest this SnapID reads: update SnapID to load this model</source>
        <translation>スキーマ %1 は、この SnapID が読める最新のスキーマ %2 より新しいです。このモデルを読み込むには SnapID を更新してください</translation>
    </message>
    <message>
        <source>expected at least the assembly phase</source>
        <translation>少なくとも嵌合フェーズが必要です</translation>
    </message>
    <message>
        <source>the first phase must be assembly, got %1</source>
        <translation>最初のフェーズは嵌合でなければなりませんが、%1 でした</translation>
    </message>
    <message>
        <source>%1 appears twice</source>
        <translation>%1 が 2 回現れます</translation>
    </message>
    <message>
        <source>expected a trial object, got %1</source>
        <translation>試行のオブジェクトが必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>%1 is not a valid trial id (one or more of A-Z a-z 0-9 _ . -)</source>
        <translation>%1 は有効な試行 ID ではありません（A-Z a-z 0-9 _ . - の 1 文字以上）</translation>
    </message>
    <message>
        <source>expected an object {dx_mm, dtheta_z_deg}, got %1</source>
        <translation>オブジェクト {dx_mm, dtheta_z_deg} が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected &quot;success&quot; or &quot;failure&quot;, got %1</source>
        <translation>&quot;success&quot; または &quot;failure&quot; が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected an object of phase files, got %1</source>
        <translation>フェーズファイルのオブジェクトが必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>unknown phase (expected assembly, probe_px or probe_nx)</source>
        <translation>不明なフェーズです（assembly、probe_px、probe_nx のいずれか）</translation>
    </message>
    <message>
        <source>missing (every trial needs its assembly phase file)</source>
        <translation>ありません（どの試行にも嵌合フェーズのファイルが必要です）</translation>
    </message>
    <message>
        <source>missing; this is not a SnapID dataset (expected &quot;snapid-dataset&quot;)</source>
        <translation>ありません。これは SnapID のデータセットではありません（&quot;snapid-dataset&quot; が必要です）</translation>
    </message>
    <message>
        <source>expected &quot;snapid-dataset&quot;, got %1; this is not a SnapID dataset</source>
        <translation>&quot;snapid-dataset&quot; が必要ですが、%1 でした。これは SnapID のデータセットではありません</translation>
    </message>
    <message>
        <source>expected the integer 1, got %1</source>
        <translation>整数 1 が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>unsupported dataset version %1; this SnapID reads version 1 only</source>
        <translation>対応していないデータセットのバージョン %1 です。この SnapID が読めるのはバージョン 1 だけです</translation>
    </message>
    <message>
        <source>expected a positive number, got %1</source>
        <translation>正の数が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected &quot;sensor&quot; or &quot;tool&quot;, got %1</source>
        <translation>&quot;sensor&quot; または &quot;tool&quot; が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected an array of trials, got %1</source>
        <translation>試行の配列が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>duplicate id %1 (also trials[%2])</source>
        <translation>ID %1 が重複しています（trials[%2] にもあります）</translation>
    </message>
    <message>
        <source>empty path</source>
        <translation>パスが空です</translation>
    </message>
    <message>
        <source>the path contains a NUL character</source>
        <translation>パスに NUL 文字が含まれています</translation>
    </message>
    <message>
        <source>absolute path %1 (paths are relative to the dataset folder)</source>
        <translation>絶対パス %1 です（パスはデータセットフォルダからの相対パスです）</translation>
    </message>
    <message>
        <source>path %1 leaves the dataset folder</source>
        <translation>パス %1 はデータセットフォルダの外を指しています</translation>
    </message>
    <message>
        <source>path %1 does not name a file</source>
        <translation>パス %1 はファイルを指していません</translation>
    </message>
    <message>
        <source>path %1 is the dataset.json file itself</source>
        <translation>パス %1 は dataset.json そのものです</translation>
    </message>
    <message>
        <source>version %1 is not supported (this Studio reads version %2)</source>
        <translation>バージョン %1 には対応していません（この Studio が読めるのはバージョン %2 です）</translation>
    </message>
    <message>
        <source>must be &quot;virtual&quot; or a cell description path</source>
        <translation>&quot;virtual&quot; またはセル記述ファイルのパスでなければなりません</translation>
    </message>
    <message>
        <source>must be a folder name under datasets/, not a path</source>
        <translation>datasets/ の下のフォルダ名でなければならず、パスは使えません</translation>
    </message>
    <message>
        <source>must be a folder name inside the project</source>
        <translation>プロジェクト内のフォルダ名でなければなりません</translation>
    </message>
    <message>
        <source>must be a model version (a file name under models/ without .json)</source>
        <translation>モデルのバージョン（models/ の下の .json を除いたファイル名）でなければなりません</translation>
    </message>
    <message>
        <source>must be a version number (1 or more) or null</source>
        <translation>バージョン番号（1 以上）または null でなければなりません</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not deploy or activate</source>
        <translation>&quot;%1&quot; は deploy でも activate でもありません</translation>
    </message>
    <message>
        <source>must be 1 or more</source>
        <translation>1 以上でなければなりません</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not trained, edited or imported</source>
        <translation>&quot;%1&quot; は trained、edited、imported のいずれでもありません</translation>
    </message>
    <message>
        <source>expected a SHA-256 digest (64 lower-case hex digits) or &quot;&quot;</source>
        <translation>SHA-256 ダイジェスト（小文字の 16 進数 64 桁）または &quot;&quot; が必要です</translation>
    </message>
    <message>
        <source>expected an object or null, got %1</source>
        <translation>オブジェクトまたは null が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>&apos;%1&apos; appears twice</source>
        <translation>&apos;%1&apos; が 2 回現れます</translation>
    </message>
    <message>
        <source>the plan has no trials</source>
        <translation>計画に試行がありません</translation>
    </message>
    <message>
        <source>must be &quot;start-pose&quot; or &quot;probe-pose&quot; (got &quot;%1&quot;)</source>
        <translation>&quot;start-pose&quot; または &quot;probe-pose&quot; でなければなりません（値は &quot;%1&quot;）</translation>
    </message>
    <message>
        <source>must be &gt;= 0 (0: off)</source>
        <translation>0 以上でなければなりません（0: 無効）</translation>
    </message>
    <message>
        <source>must be in 1..65535 (got %1)</source>
        <translation>1..65535 の範囲でなければなりません（値は %1）</translation>
    </message>
    <message>
        <source>must be an array of three numbers [x, y, z]</source>
        <translation>3 つの数値の配列 [x, y, z] でなければなりません</translation>
    </message>
    <message>
        <source>must be in 0..500 Hz (0: the controller&apos;s rate)</source>
        <translation>0..500 Hz の範囲でなければなりません（0: コントローラの周期）</translation>
    </message>
    <message>
        <source>must be a Modbus address in 1..247</source>
        <translation>1..247 の Modbus アドレスでなければなりません</translation>
    </message>
    <message>
        <source>must be &quot;serial&quot; or &quot;urcap&quot; (got &quot;%1&quot;)</source>
        <translation>&quot;serial&quot; または &quot;urcap&quot; でなければなりません（値は &quot;%1&quot;）</translation>
    </message>
    <message>
        <source>must be &quot;virtual&quot; or &quot;ur3&quot; (got &quot;%1&quot;)</source>
        <translation>&quot;virtual&quot; または &quot;ur3&quot; でなければなりません（値は &quot;%1&quot;）</translation>
    </message>
    <message>
        <source>a virtual cell has no robot connection (kind &quot;ur3&quot;?)</source>
        <translation>仮想セルにはロボットの接続はありません（kind &quot;ur3&quot; では？）</translation>
    </message>
    <message>
        <source>a virtual cell has no sensor connection (kind &quot;ur3&quot;?)</source>
        <translation>仮想セルにはセンサの接続はありません（kind &quot;ur3&quot; では？）</translation>
    </message>
    <message>
        <source>must be below body.plugHeight_mm</source>
        <translation>body.plugHeight_mm より小さくなければなりません</translation>
    </message>
    <message>
        <source>must be in [0, 1.5) (got %1)</source>
        <translation>[0, 1.5) の範囲でなければなりません（値は %1）</translation>
    </message>
    <message>
        <source>must exceed hook.undercut_mm</source>
        <translation>hook.undercut_mm より大きくなければなりません</translation>
    </message>
    <message>
        <source>self-locks with material.friction (mu tan a &gt;= 1)</source>
        <translation>material.friction で自己ロックします（mu tan a &gt;= 1）</translation>
    </message>
    <message>
        <source>is shorter than the catch (%1 mm)</source>
        <translation>かかり（%1 mm）より短いです</translation>
    </message>
    <message>
        <source>must list at least one hook</source>
        <translation>フックを 1 つ以上挙げなければなりません</translation>
    </message>
    <message>
        <source>duplicate hook name &apos;%1&apos;</source>
        <translation>フック名 &apos;%1&apos; が重複しています</translation>
    </message>
    <message>
        <source>position and normal must be finite</source>
        <translation>位置と法線は有限でなければなりません</translation>
    </message>
    <message>
        <source>the part seats before the hooks clear the latch lip (tips must reach %1 mm below the rim)</source>
        <translation>フックがラッチの縁を越える前に部品が着座します（先端は縁の %1 mm 下まで届かなければなりません）</translation>
    </message>
    <message>
        <source>No such file or directory</source>
        <translation>そのようなファイルやディレクトリはありません</translation>
    </message>
    <message>
        <source>Permission denied</source>
        <translation>アクセス権がありません</translation>
    </message>
    <message>
        <source>Operation not permitted</source>
        <translation>操作が許可されていません</translation>
    </message>
    <message>
        <source>No space left on device</source>
        <translation>デバイスに空き領域がありません</translation>
    </message>
    <message>
        <source>Disk quota exceeded</source>
        <translation>ディスク クォータを超えました</translation>
    </message>
    <message>
        <source>File exists</source>
        <translation>ファイルが既に存在します</translation>
    </message>
    <message>
        <source>Not a directory</source>
        <translation>ディレクトリではありません</translation>
    </message>
    <message>
        <source>Is a directory</source>
        <translation>ディレクトリです</translation>
    </message>
    <message>
        <source>Read-only file system</source>
        <translation>読み取り専用のファイルシステムです</translation>
    </message>
    <message>
        <source>Directory not empty</source>
        <translation>ディレクトリが空ではありません</translation>
    </message>
    <message>
        <source>File name too long</source>
        <translation>ファイル名が長すぎます</translation>
    </message>
    <message>
        <source>Input/output error</source>
        <translation>入出力エラーです</translation>
    </message>
    <message>
        <source>Device or resource busy</source>
        <translation>デバイスまたはリソースが使用中です</translation>
    </message>
    <message>
        <source>%1: cannot read: %2</source>
        <translation>%1: 読み込めません: %2</translation>
    </message>
    <message>
        <source>cannot create %1: %2</source>
        <translation>%1 を作成できません: %2</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>%1 に書き込めません: %2</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>%1 を開けません: %2</translation>
    </message>
    <message>
        <source>cannot open directory %1: %2</source>
        <translation>ディレクトリ %1 を開けません: %2</translation>
    </message>
    <message>
        <source>cannot flush directory %1: %2</source>
        <translation>ディレクトリ %1 をディスクに書き出せません: %2</translation>
    </message>
    <message>
        <source>cannot flush the file system of %1: %2</source>
        <translation>%1 のファイルシステムをディスクに書き出せません: %2</translation>
    </message>
    <message>
        <source>cannot exchange %1 and %2: %3</source>
        <translation>%1 と %2 を入れ替えられません: %3</translation>
    </message>
    <message>
        <source>cannot rename %1 to %2: %3</source>
        <translation>%1 の名前を %2 に変更できません: %3</translation>
    </message>
    <message>
        <source>%1: cannot create: %2</source>
        <translation>%1: 作成できません: %2</translation>
    </message>
    <message>
        <source>%1: cannot create the project folder: %2</source>
        <translation>%1: プロジェクトフォルダを作成できません: %2</translation>
    </message>
    <message>
        <source>%1: cannot create the models folder: %2</source>
        <translation>%1: モデルフォルダを作成できません: %2</translation>
    </message>
    <message>
        <source>%1: cannot open the registry lock: %2</source>
        <translation>%1: レジストリのロックファイルを開けません: %2</translation>
    </message>
    <message>
        <source>%1: cannot lock the registry: %2</source>
        <translation>%1: レジストリをロックできません: %2</translation>
    </message>
    <message>
        <source>model: phases[%1] (%2): t_span %3 differs from settings.%4 %5; a model stores t_span once, in its settings</source>
        <translation>model: phases[%1]（%2）: t_span %3 が settings.%4 の %5 と異なります。モデルは t_span を settings に 1 回だけ保持します</translation>
    </message>
    <message>
        <source>null, but the model has a %1 phase, whose t_span it holds</source>
        <translation>null ですが、モデルには t_span を必要とする%1フェーズがあります</translation>
    </message>
    <message>
        <source>%1: cannot open %2</source>
        <translation>%1: %2を開けません</translation>
    </message>
    <message>
        <source>%1: cannot read %2</source>
        <translation>%1: %2を読み込めません</translation>
    </message>
    <message>
        <source>%1: %2 is %3 MiB, more than the %4 MiB a SnapID JSON file may have</source>
        <translation>%1: %2は %3 MiB で、SnapID の JSON ファイルの上限 %4 MiB を超えています</translation>
    </message>
    <message>
        <source>the model registry</source>
        <translation>モデルレジストリ</translation>
    </message>
    <message>
        <source>the registry entry</source>
        <translation>レジストリの項目</translation>
    </message>
    <message>
        <source>the campaign state</source>
        <translation>キャンペーンの状態</translation>
    </message>
    <message>
        <source>the part description</source>
        <translation>部品記述</translation>
    </message>
    <message>
        <source>the campaign plan</source>
        <translation>キャンペーン計画</translation>
    </message>
    <message>
        <source>the cell description</source>
        <translation>セル記述</translation>
    </message>
    <message>
        <source>the run log</source>
        <translation>実行ログ</translation>
    </message>
    <message>
        <source>the model file</source>
        <translation>モデルファイル</translation>
    </message>
    <message>
        <source>the offset list</source>
        <translation>オフセットの一覧</translation>
    </message>
    <message>
        <source>%1: cannot be read (not a SnapID project folder?)</source>
        <translation>%1: 読み込めません（SnapID のプロジェクトフォルダではない？）</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>オブジェクト</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>配列</translation>
    </message>
    <message>
        <source>object</source>
        <translation>オブジェクト</translation>
    </message>
    <message>
        <source>array</source>
        <translation>配列</translation>
    </message>
    <message>
        <source>string</source>
        <translation>文字列</translation>
    </message>
    <message>
        <source>number</source>
        <translation>数値</translation>
    </message>
    <message>
        <source>boolean</source>
        <translation>真偽値</translation>
    </message>
    <message>
        <source>a box well inside the UR3&apos;s 500 mm reach</source>
        <translation>UR3 の到達範囲 500 mm に十分収まる箱</translation>
    </message>
    <message>
        <source>a tool turn that keeps the part in the gripper&apos;s hold</source>
        <translation>部品をグリッパに保持したままにできるツールの回転</translation>
    </message>
    <message>
        <source>the UR3&apos;s tool speed, 1 m/s</source>
        <translation>UR3 のツール速度 1 m/s</translation>
    </message>
    <message>
        <source>SnapID&apos;s bound for a tool holding a part</source>
        <translation>部品を持つツールに対する SnapID の上限</translation>
    </message>
    <message>
        <source>the UR3&apos;s slowest joints, 180 deg/s</source>
        <translation>UR3 の最も遅い関節 180 deg/s</translation>
    </message>
    <message>
        <source>below the FT300&apos;s range, 300 N: a saturated reading cannot reach it</source>
        <translation>FT300 の測定範囲 300 N 未満: 飽和した読みでは届かない値</translation>
    </message>
    <message>
        <source>below the FT300&apos;s range, 30 N m: a saturated reading cannot reach it</source>
        <translation>FT300 の測定範囲 30 N m 未満: 飽和した読みでは届かない値</translation>
    </message>
    <message>
        <source>a short move inside the workspace box</source>
        <translation>作業領域の箱の中の短い移動</translation>
    </message>
    <message>
        <source>a shift inside the workspace box</source>
        <translation>作業領域の箱の中のずれ</translation>
    </message>
    <message>
        <source>a turn inside the workspace rotation</source>
        <translation>作業領域の回転の範囲内の回転</translation>
    </message>
    <message>
        <source>a bounded number of presses on one part</source>
        <translation>1 つの部品を押す回数の上限</translation>
    </message>
    <message>
        <source>two FT300 frames (10 ms each) at least, one second at most</source>
        <translation>少なくとも FT300 の 2 フレーム（各 10 ms）、最大 1 秒</translation>
    </message>
    <message>
        <source>%1:%2: JSON nesting deeper than %3 levels</source>
        <translation>%1:%2: JSON の入れ子が %3 段より深くなっています</translation>
    </message>
    <message>
        <source>%1: expected a JSON object at the top level, got %2</source>
        <translation>%1: 最上位に JSON オブジェクトが必要ですが、%2 でした</translation>
    </message>
    <message>
        <source>%1: missing, but an interrupted save left the previous version at %2; saving again restores it, or rename it back</source>
        <translation>%1: ありませんが、中断された保存が以前の版を %2 に残しています。もう一度保存すると元に戻ります（または名前を戻してください）</translation>
    </message>
    <message>
        <source>cannot create the dataset %1: %2</source>
        <translation>データセット %1 を作成できません: %2</translation>
    </message>
    <message>
        <source>cannot save the dataset to %1: %2</source>
        <translation>データセットを %1 に保存できません: %2</translation>
    </message>
    <message>
        <source>cannot append to %1: %2</source>
        <translation>%1 に追加できません: %2</translation>
    </message>
    <message>
        <source>it is a file, not a folder</source>
        <translation>フォルダではなくファイルです</translation>
    </message>
    <message>
        <source>it exists and is not a folder</source>
        <translation>既に存在し、フォルダではありません</translation>
    </message>
    <message>
        <source>the folder exists, is not empty and has no dataset.json; refusing to replace it</source>
        <translation>フォルダが既に存在し、空ではなく、dataset.json もありません。置き換えを拒否します</translation>
    </message>
    <message>
        <source>the folder is not empty and is not a dataset (no dataset.json; it holds %1): choose a new or empty folder, or an existing dataset</source>
        <translation>フォルダが空ではなく、データセットでもありません（dataset.json がなく、%1 があります）。新しいフォルダか空のフォルダ、または既存のデータセットを選んでください</translation>
    </message>
    <message>
        <source>trial %1 is already in the dataset</source>
        <translation>試行 %1 は既にデータセットにあります</translation>
    </message>
    <message>
        <source>trial %1: file %2 is already used by another phase file</source>
        <translation>試行 %1: ファイル %2 は既に別のフェーズファイルが使っています</translation>
    </message>
    <message>
        <source>phase %1: edited after the self-calibration: recalibrated on %2 out-of-fold trees of the edited tree (the splits chosen by hand kept, the rest grown on the other folds), the identification rule chosen again on them</source>
        <translation>フェーズ %1: 自己較正の後に編集されました。編集した決定木の %2 個のアウトオブフォールド木で再較正しました（手で選んだ分割は保持し、残りは他のフォールドで成長）。それらの上で識別ルールを選び直しました</translation>
    </message>
    <message>
        <source>start pose with offset dx %1 mm, dθz %2°</source>
        <translation>オフセット dx %1 mm、dθz %2° の開始姿勢</translation>
    </message>
    <message>
        <source>the virtual cell: the part is seated</source>
        <translation>仮想セル: 部品ははまっています</translation>
    </message>
    <message>
        <source>the virtual cell: the part is not seated</source>
        <translation>仮想セル: 部品ははまっていません</translation>
    </message>
    <message>
        <source>no insertion recorded</source>
        <translation>挿入が記録されていません</translation>
    </message>
    <message>
        <source>snap-through: Fz fell by %1 N from a peak of %2 N</source>
        <translation>スナップ: Fz がピーク %2 N から %1 N 低下しました</translation>
    </message>
    <message>
        <source>jam: the force reached %1 N (limit %2 N) with no snap before</source>
        <translation>ジャム: スナップなしに力が %1 N（制限 %2 N）に達しました</translation>
    </message>
    <message>
        <source>unclear: hardly any contact (peak Fz %1 N, below %2 N)</source>
        <translation>不明: ほとんど接触していません（Fz のピーク %1 N、%2 N 未満）</translation>
    </message>
    <message>
        <source>unclear: no snap and no jam (peak Fz %1 N, largest fall %2 N)</source>
        <translation>不明: スナップもジャムもありません（Fz のピーク %1 N、最大の低下 %2 N）</translation>
    </message>
    <message>
        <source>%1 mm in x, %2° about z</source>
        <translation>x 方向 %1 mm、z 軸回り %2°</translation>
    </message>
    <message>
        <source>%1:%2: JSON syntax error %3</source>
        <translation>%1:%2: JSON の構文エラーです（%3）</translation>
    </message>
    <message>
        <source>%1:%2: JSON %3</source>
        <translation>%1:%2: JSON を読み込めません（%3）</translation>
    </message>
    <message>
        <source>%1: invalid JSON: %2</source>
        <translation>%1: JSON として無効です（%2）</translation>
    </message>
    <message>
        <source>trials[%1] (%2): %3</source>
        <translation>試行 trials[%1]（%2）: %3</translation>
    </message>
    <message>
        <source>the id is not valid (one or more of A-Z a-z 0-9 _ . -)</source>
        <translation>ID が無効です（A-Z a-z 0-9 _ . - の 1 文字以上）</translation>
    </message>
    <message>
        <source>the offset is not finite</source>
        <translation>オフセットが有限の値ではありません</translation>
    </message>
    <message>
        <source>state %1 is outside 1..9</source>
        <translation>状態 %1 は 1..9 の範囲外です</translation>
    </message>
    <message>
        <source>outcome %1 is neither &quot;success&quot; nor &quot;failure&quot;</source>
        <translation>結果 %1 は &quot;success&quot; でも &quot;failure&quot; でもありません</translation>
    </message>
    <message>
        <source>no assembly phase</source>
        <translation>嵌合フェーズがありません</translation>
    </message>
    <message>
        <source>phase %1: no samples</source>
        <translation>フェーズ %1: サンプルがありません</translation>
    </message>
    <message>
        <source>phase %1: channel %2 has %3 samples but t has %4</source>
        <translation>フェーズ %1: チャンネル %2 のサンプルは %3 個ですが、t は %4 個です</translation>
    </message>
    <message>
        <source>phase %1: sample %2: t is not finite</source>
        <translation>フェーズ %1: サンプル %2: t が有限の値ではありません</translation>
    </message>
    <message>
        <source>phase %1: sample %2: t = %3 is not greater than the previous t = %4</source>
        <translation>フェーズ %1: サンプル %2: t = %3 が直前の t = %4 より大きくありません</translation>
    </message>
    <message>
        <source>phase %1: sample %2: %3 is NaN or infinite</source>
        <translation>フェーズ %1: サンプル %2: %3 が NaN または無限大です</translation>
    </message>
    <message>
        <source>phase %1: %2</source>
        <translation>フェーズ %1: %2</translation>
    </message>
    <message>
        <source>duplicate id (also trials[%1])</source>
        <translation>ID が重複しています（trials[%1] にもあります）</translation>
    </message>
    <message>
        <source>phase %1: file %2 is also used by %3</source>
        <translation>フェーズ %1: ファイル %2 は %3 でも使われています</translation>
    </message>
    <message>
        <source>sample_rate_hz must be a positive number, got %1</source>
        <translation>sample_rate_hz は正の数でなければなりませんが、%1 でした</translation>
    </message>
    <message>
        <source>frame must be &quot;sensor&quot; or &quot;tool&quot;, got %1</source>
        <translation>frame は &quot;sensor&quot; または &quot;tool&quot; でなければなりませんが、%1 でした</translation>
    </message>
    <message>
        <source>cannot write dataset.json: %1</source>
        <translation>dataset.json を書き込めません（%1）</translation>
    </message>
    <message>
        <source>file system error: %1</source>
        <translation>ファイルシステムのエラー: %1</translation>
    </message>
    <message>
        <source>file system error on %1: %2</source>
        <translation>%1 でファイルシステムのエラー: %2</translation>
    </message>
    <message>
        <source>file system error on %1 and %2: %3</source>
        <translation>%1 と %2 でファイルシステムのエラー: %3</translation>
    </message>
    <message>
        <source>%1: cannot create the runs folder: %2</source>
        <translation>%1: 実行ログのフォルダを作成できません: %2</translation>
    </message>
    <message>
        <source>start pose with offset dx %1 mm, dtheta_z %2 deg</source>
        <translation>オフセット dx %1 mm、dθz %2° の開始姿勢</translation>
    </message>
    <message>
        <source>%1 deg about z</source>
        <translation>z 軸回り %1°</translation>
    </message>
    <message>
        <source>%1 mm in x, %2 deg about z</source>
        <translation>x 方向 %1 mm、z 軸回り %2°</translation>
    </message>
    <message>
        <source>offset suggestion: the dataset has no labelled trial with an offset</source>
        <translation>オフセットの提案: データセットにオフセット付きのラベル済み試行がありません</translation>
    </message>
    <message>
        <source>sparse coverage</source>
        <translation>試行がまばらな範囲</translation>
    </message>
    <message>
        <source>success boundary, nearest trial %1 steps away</source>
        <translation>成功の境界、最も近い試行まで %1 ステップ</translation>
    </message>
    <message>
        <source>unsure near %1</source>
        <translation>%1 の近くで判定が不確か</translation>
    </message>
    <message>
        <source>unsure near %1; success boundary, nearest trial %2 steps away</source>
        <translation>%1 の近くで判定が不確か。成功の境界、最も近い試行まで %2 ステップ</translation>
    </message>
    <message>
        <source>%1 (margin %2)</source>
        <translation>%1（マージン %2）</translation>
    </message>
    <message>
        <source>%1 (margin %2, wrong)</source>
        <translation>%1（マージン %2、誤判定）</translation>
    </message>
    <message>
        <source>%1 (margin %2, phases disagree)</source>
        <translation>%1（マージン %2、フェーズ間で判定が不一致）</translation>
    </message>
    <message>
        <source>%1 (margin %2, wrong, phases disagree)</source>
        <translation>%1（マージン %2、誤判定、フェーズ間で判定が不一致）</translation>
    </message>
    <message>
        <source>%1 (margin %2), %3</source>
        <translation>%1（マージン %2）、%3</translation>
    </message>
    <message>
        <source>%1 (margin %2, wrong), %3</source>
        <translation>%1（マージン %2、誤判定）、%3</translation>
    </message>
    <message>
        <source>%1 (margin %2, phases disagree), %3</source>
        <translation>%1（マージン %2、フェーズ間で判定が不一致）、%3</translation>
    </message>
    <message>
        <source>%1 (margin %2, wrong, phases disagree), %3</source>
        <translation>%1（マージン %2、誤判定、フェーズ間で判定が不一致）、%3</translation>
    </message>
    <message>
        <source>%1: not saved</source>
        <translation>%1: 保存されませんでした</translation>
    </message>
    <message>
        <source>%1: not saved: [json.exception.type_error.316] %2</source>
        <translation>%1: 保存されませんでした: 有効な UTF-8 ではないテキストがあります（%2）</translation>
    </message>
    <message>
        <source>model registry entry</source>
        <translation>モデルレジストリの項目</translation>
    </message>
    <message>
        <source>not valid UTF-8 text</source>
        <translation>有効な UTF-8 のテキストではありません</translation>
    </message>
    <message>
        <source>%1: holds no campaign.json to append to</source>
        <translation>%1: 追加先となる campaign.json がありません</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>dx %1 mm, dθz %2°</source>
        <translation>dx %1 mm、dθz %2°</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1 min</source>
        <translation>%1 分</translation>
    </message>
    <message>
        <source>%1 h</source>
        <translation>%1 時間</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>実行</translation>
    </message>
    <message>
        <source>Run Insertion…</source>
        <translation>挿入を実行…</translation>
    </message>
    <message>
        <source>Show the Run dock: insert at an offset, see the decision and the recovery plan</source>
        <translation>実行ドックを表示：オフセットを指定して挿入し、判定結果と回復動作計画を確認します</translation>
    </message>
    <message>
        <source>nominal</source>
        <translation>公称位置</translation>
    </message>
    <message>
        <source>x %1 mm, y %2 mm, z %3 mm from the nominal</source>
        <translation>公称位置から x %1 mm、y %2 mm、z %3 mm</translation>
    </message>
    <message>
        <source>under 0.1 s</source>
        <translation>0.1 秒未満</translation>
    </message>
</context>
<context>
    <name>SetTrialsExcludedCommand</name>
    <message>
        <source>Exclude %1</source>
        <translation>%1 を除外</translation>
    </message>
    <message>
        <source>Include %1</source>
        <translation>%1 を含める</translation>
    </message>
    <message numerus="yes">
        <source>%n trials</source>
        <translation>
            <numerusform>%n 件の試行</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>snapid::studio::CalibrationReport</name>
    <message>
        <source>predicted probability of the decided state</source>
        <translation>決定した状態の予測確率</translation>
    </message>
    <message>
        <source>observed right</source>
        <translation>実際の正解率</translation>
    </message>
    <message>
        <source>Brier %1 → %2</source>
        <translation>Brier %1 → %2</translation>
    </message>
    <message>
        <source>dashed: raw</source>
        <translation>破線: 較正前</translation>
    </message>
    <message>
        <source>Self-calibration (out-of-fold, inside the training set)</source>
        <translation>自己較正（学習データ内のアウトオブフォールド）</translation>
    </message>
    <message>
        <source>Not self-calibrated: the paper&apos;s fixed rule applies.</source>
        <translation>自己較正なし: 論文の固定ルールを使用します。</translation>
    </message>
    <message>
        <source>Chosen rule:</source>
        <translation>選択されたルール:</translation>
    </message>
    <message>
        <source>Out of fold (%1 folds): assembly only %2, final %3 (probed %4, improved %5, deteriorated %6); the paper&apos;s rule: final %7.</source>
        <translation>アウトオブフォールド（%1 分割）: 組付けのみ %2、最終 %3（探索 %4、改善 %5、悪化 %6）; 論文のルール: 最終 %7。</translation>
    </message>
    <message>
        <source>p %1, C %2, gamma %3</source>
        <translation>p %1、C %2、gamma %3</translation>
    </message>
    <message>
        <source>per tree: %1</source>
        <translation>木ごと: %1</translation>
    </message>
    <message>
        <source>node %1: %2</source>
        <translation>ノード %1: %2</translation>
    </message>
    <message>
        <source>per node: %1</source>
        <translation>ノードごと: %1</translation>
    </message>
    <message>
        <source>no held-out estimate (no outer fold could be trained)</source>
        <translation>ホールドアウト推定なし (外側の分割を学習できませんでした)</translation>
    </message>
    <message>
        <source>held-out success %1 ± %2 over %3 nested folds</source>
        <translation>ホールドアウト成功率 %1 ± %2 (入れ子の %3 分割)</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>警告: %1</translation>
    </message>
    <message>
        <source>Search (nested cross-validation inside the training set):</source>
        <translation>探索 (学習セット内の入れ子交差検証):</translation>
    </message>
    <message>
        <source>walk: by probability (each node&apos;s side of P = 0.5)</source>
        <translation>木の辿り方: 確率による (各ノードで P = 0.5 のどちら側か)</translation>
    </message>
    <message>
        <source>walk: by sign where a node&apos;s held-out decisions separate it, else by probability</source>
        <translation>木の辿り方: ノードのホールドアウト判定が試行を分けるところは符号、それ以外は確率による</translation>
    </message>
</context>
<context>
    <name>snapid::studio::CameraDock</name>
    <message>
        <source>Camera</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <source>Shows the camera: a device, a stream or a video file</source>
        <translation>カメラを表示：デバイス、ストリーム、または動画ファイル</translation>
    </message>
</context>
<context>
    <name>snapid::studio::CellSession</name>
    <message>
        <source>virtual UR3</source>
        <translation>仮想 UR3</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>待機中</translation>
    </message>
    <message>
        <source>stopping</source>
        <translation>停止中</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>移動中</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>未接続</translation>
    </message>
    <message>
        <source>normal</source>
        <translation>正常</translation>
    </message>
    <message>
        <source>stopped: %1</source>
        <translation>停止：%1</translation>
    </message>
    <message>
        <source>stopped by the user</source>
        <translation>ユーザーによる停止</translation>
    </message>
    <message>
        <source>the virtual FT300</source>
        <translation>仮想 FT300</translation>
    </message>
    <message>
        <source>FT300 (URCap stream %1:%2)</source>
        <translation>FT300（URCap ストリーム %1:%2）</translation>
    </message>
    <message>
        <source>FT300 (serial %1)</source>
        <translation>FT300（シリアル %1）</translation>
    </message>
</context>
<context>
    <name>snapid::studio::CheckedSpinBox</name>
    <message>
        <source>%1 to %2%3</source>
        <translation>%1〜%2%3</translation>
    </message>
    <message>
        <source>“%1” is not a number from %2.</source>
        <translation>「%1」は %2 の範囲の数値ではありません。</translation>
    </message>
</context>
<context>
    <name>snapid::studio::CollectionCellCheckPage</name>
    <message>
        <source>Cell check</source>
        <translation>セルの確認</translation>
    </message>
    <message>
        <source>Start campaign</source>
        <translation>キャンペーンを開始</translation>
    </message>
    <message>
        <source>Zero the sensor</source>
        <translation>センサのゼロ点調整</translation>
    </message>
    <message>
        <source>not zeroed</source>
        <translation>ゼロ点未調整</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>ロボット</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>センサ</translation>
    </message>
    <message>
        <source>Zero</source>
        <translation>ゼロ点</translation>
    </message>
    <message>
        <source>Start pose</source>
        <translation>開始姿勢</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>ステップ</translation>
    </message>
    <message>
        <source>−x</source>
        <translation>−x</translation>
    </message>
    <message>
        <source>+x</source>
        <translation>+x</translation>
    </message>
    <message>
        <source>+y</source>
        <translation>+y</translation>
    </message>
    <message>
        <source>−y</source>
        <translation>−y</translation>
    </message>
    <message>
        <source>Up (−z)</source>
        <translation>上へ (−z)</translation>
    </message>
    <message>
        <source>Down (+z)</source>
        <translation>下へ (+z)</translation>
    </message>
    <message>
        <source>Go to the start pose</source>
        <translation>開始姿勢へ移動</translation>
    </message>
    <message>
        <source>The part in the gripper is at the nominal start pose above the fixture</source>
        <translation>グリッパの部品が治具上方の公称開始姿勢にあります</translation>
    </message>
    <message>
        <source>Limit in force</source>
        <translation>有効な制限</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>値</translation>
    </message>
    <message>
        <source>✔ %1 connected</source>
        <translation>✔ %1 接続済み</translation>
    </message>
    <message>
        <source>✘ not connected</source>
        <translation>✘ 未接続</translation>
    </message>
    <message>
        <source>✔ connected</source>
        <translation>✔ 接続済み</translation>
    </message>
    <message>
        <source>Jogged from the start pose: x %1 mm, y %2 mm, z %3 mm</source>
        <translation>開始姿勢からジョグ移動：x %1 mm、y %2 mm、z %3 mm</translation>
    </message>
    <message>
        <source>The last jog did not complete: %1</source>
        <translation>直前のジョグ移動が完了しませんでした：%1</translation>
    </message>
    <message>
        <source>zeroing…</source>
        <translation>ゼロ点調整中…</translation>
    </message>
    <message>
        <source>✔ zeroed at %1</source>
        <translation>✔ %1 にゼロ点調整済み</translation>
    </message>
    <message>
        <source>✘ %1</source>
        <translation>✘ %1</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Robot and sensor connected, the sensor zeroed, the start pose confirmed or taught.</source>
        <translation>ロボットと力覚センサが接続され、センサのゼロ点調整が済み、開始姿勢が確認またはティーチングされていること。</translation>
    </message>
    <message>
        <source>Teach start pose</source>
        <translation>開始姿勢をティーチング</translation>
    </message>
    <message>
        <source>The jogged pose becomes the start pose of this campaign&apos;s trials (kept in the project)</source>
        <translation>ジョグ移動した姿勢をこのキャンペーンの試行の開始姿勢にします（プロジェクトに保存）</translation>
    </message>
    <message>
        <source>Reset to nominal</source>
        <translation>公称値に戻す</translation>
    </message>
    <message>
        <source>The trials start from the nominal start pose again</source>
        <translation>試行を再び公称の開始姿勢から始めます</translation>
    </message>
    <message>
        <source>Go to the start pose first, then jog</source>
        <translation>先に開始姿勢へ移動してからジョグ移動してください</translation>
    </message>
    <message>
        <source>Start pose of the trials: %1</source>
        <translation>試行の開始姿勢：%1</translation>
    </message>
    <message>
        <source>nominal</source>
        <translation>公称位置</translation>
    </message>
    <message>
        <source>taught, %1</source>
        <translation>ティーチング済み、%1</translation>
    </message>
    <message>
        <source>Not taught: %1</source>
        <translation>ティーチングされていません：%1</translation>
    </message>
    <message>
        <source>the tool is rotated from the nominal orientation; go to the start pose and jog in x, y and z only</source>
        <translation>ツールが公称の向きから回転しています：開始姿勢へ移動し、x・y・z 方向のみにジョグ移動してください</translation>
    </message>
    <message>
        <source>a trial&apos;s start pose would leave the safety envelope: %1</source>
        <translation>試行の開始姿勢が安全エンベロープの外に出ます：%1</translation>
    </message>
    <message>
        <source>Collection: start pose not taught: %1</source>
        <translation>データ収集：開始姿勢はティーチングされませんでした：%1</translation>
    </message>
    <message>
        <source>Collection: start pose taught: %1</source>
        <translation>データ収集：開始姿勢をティーチングしました：%1</translation>
    </message>
    <message>
        <source>Collection: start pose reset to the nominal</source>
        <translation>データ収集：開始姿勢を公称値に戻しました</translation>
    </message>
    <message>
        <source>the arm has no safety envelope to teach against</source>
        <translation>アームには、ティーチングの基準となる安全エンベロープがありません</translation>
    </message>
    <message>
        <source>Zeroes the sensor where the arm is: go to the start pose first, the part free of contact</source>
        <translation>アームの現在位置でセンサのゼロ点調整を行います：先に開始姿勢へ移動し、部品が何にも接触していない状態にしてください</translation>
    </message>
    <message>
        <source>Zero at the start pose: press &lt;i&gt;Go to the start pose&lt;/i&gt; first.</source>
        <translation>ゼロ点調整は開始姿勢で行います：先に&lt;i&gt;開始姿勢へ移動&lt;/i&gt;を押してください。</translation>
    </message>
</context>
<context>
    <name>snapid::studio::CollectionPlanPage</name>
    <message>
        <source>Plan</source>
        <translation>計画</translation>
    </message>
    <message>
        <source>The start-pose offsets to visit, how often and in which order.</source>
        <translation>巡回する開始姿勢のオフセット、その回数と順序。</translation>
    </message>
    <message>
        <source>The dataset folder in the project (datasets/NAME) the campaign writes</source>
        <translation>キャンペーンが書き込むプロジェクト内のデータセットフォルダ (datasets/NAME)</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>格子</translation>
    </message>
    <message>
        <source>Random offsets</source>
        <translation>ランダムなオフセット</translation>
    </message>
    <message>
        <source>CSV file of offsets</source>
        <translation>オフセットの CSV ファイル</translation>
    </message>
    <message>
        <source>Suggest more (from the model)</source>
        <translation>追加を提案（モデルから）</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>dx range ±</source>
        <translation>dx の範囲 ±</translation>
    </message>
    <message>
        <source>dx step</source>
        <translation>dx の刻み</translation>
    </message>
    <message>
        <source>dθz range ±</source>
        <translation>dθz の範囲 ±</translation>
    </message>
    <message>
        <source>dθz step</source>
        <translation>dθz の刻み</translation>
    </message>
    <message>
        <source>Offsets</source>
        <translation>オフセット</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>シード</translation>
    </message>
    <message>
        <source>offsets.csv (columns dx_mm, dtheta_z_deg)</source>
        <translation>offsets.csv（列 dx_mm, dtheta_z_deg）</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>参照…</translation>
    </message>
    <message>
        <source>Suggest</source>
        <translation>提案</translation>
    </message>
    <message>
        <source>Shuffle the order</source>
        <translation>順序をシャッフル</translation>
    </message>
    <message>
        <source>Seeds the order and every trial&apos;s own randomness</source>
        <translation>順序と各試行の乱数のシード</translation>
    </message>
    <message>
        <source>Probing (±x moves after the assembly stop)</source>
        <translation>探り動作（嵌合停止後の ±x 移動）</translation>
    </message>
    <message>
        <source>Dataset</source>
        <translation>データセット</translation>
    </message>
    <message>
        <source>Offsets from</source>
        <translation>オフセットの指定方法</translation>
    </message>
    <message>
        <source>Repeats</source>
        <translation>繰り返し回数</translation>
    </message>
    <message>
        <source>Order seed</source>
        <translation>順序のシード</translation>
    </message>
    <message numerus="yes">
        <source>%n offset(s) where the model is least sure.</source>
        <translation>
            <numerusform>モデルの確信度が最も低いオフセット %n 件。</numerusform>
        </translation>
    </message>
    <message>
        <source>Offsets where the active model is least sure of the active dataset.</source>
        <translation>有効なモデルが有効なデータセットに対して最も確信の低いオフセット。</translation>
    </message>
    <message>
        <source>Needs a model and a dataset in the project.</source>
        <translation>プロジェクトにモデルとデータセットが必要です。</translation>
    </message>
    <message>
        <source>Choose a CSV file of offsets.</source>
        <translation>オフセットの CSV ファイルを選んでください。</translation>
    </message>
    <message>
        <source>Press Suggest to compute the offsets.</source>
        <translation>「提案」を押すとオフセットを計算します。</translation>
    </message>
    <message>
        <source>%1 offsets × %2 = &lt;b&gt;%3 trials&lt;/b&gt;, about %4 min (%5 s per trial, without the operator&apos;s time)</source>
        <translation>%1 オフセット × %2 = &lt;b&gt;%3 試行&lt;/b&gt;、約 %4 分（1 試行 %5 秒、オペレータの作業時間を除く）</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV ファイル (*.csv);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>計算中…</translation>
    </message>
    <message>
        <source>Open or create a project first: the campaign is written into its datasets folder.</source>
        <translation>先にプロジェクトを開くか作成してください：キャンペーンはそのデータセットフォルダに書き込まれます。</translation>
    </message>
    <message>
        <source>The project already has a dataset &apos;%1&apos;: choose another name.</source>
        <translation>プロジェクトには既にデータセット「%1」があります：別の名前を選んでください。</translation>
    </message>
    <message numerus="yes">
        <source>This plan reaches %n state(s): a model needs trials of at least two states.</source>
        <translation>
            <numerusform>この計画で得られる状態は %n 個です：モデルには少なくとも 2 つの状態の試行が必要です。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Small for the default settings (%1 folds, %2 fPCA scores): states %3 and %4 get only %5 trials together, and a fold of the split selection leaves %6 of them, too few to fit %2 scores. The tree&apos;s node for them uses %n score(s) instead and separates them less reliably. Plan more offsets or repeats for those states.</source>
        <translation>
            <numerusform>既定の設定（%1 分割、fPCA スコア %2 個）には小さい計画です：状態 %3 と %4 の試行は合わせて %5 件しかなく、分割選択の 1 分割を除くと %6 件しか残らず、%2 個のスコアを求めるには足りません。この 2 状態を分ける木のノードは代わりに %n 個のスコアを使い、分離の信頼性が下がります。これらの状態のオフセットか繰り返しを増やしてください。</numerusform>
        </translation>
    </message>
    <message>
        <source>Small for the default settings: states %1 and %2 get only %3 trials together, too few to cross-validate a split. The tree&apos;s node for them becomes a leaf, and the tree cannot identify state %4. Plan more offsets or repeats for those states.</source>
        <translation>既定の設定には小さい計画です：状態 %1 と %2 の試行は合わせて %3 件しかなく、分割を交差検証するには足りません。この 2 状態のノードは葉になり、木は状態 %4 を識別できません。これらの状態のオフセットか繰り返しを増やしてください。</translation>
    </message>
    <message>
        <source>Trials go to</source>
        <translation>試行の保存先</translation>
    </message>
    <message>
        <source>A new dataset</source>
        <translation>新しいデータセット</translation>
    </message>
    <message>
        <source>The active dataset (continue its campaign)</source>
        <translation>アクティブなデータセット（キャンペーンを続ける）</translation>
    </message>
    <message>
        <source>The plan&apos;s trials are added to the active dataset&apos;s campaign, their ids after its own; nothing recorded changes. The part and the trial procedure must be the campaign&apos;s.</source>
        <translation>計画の試行はアクティブなデータセットのキャンペーンに追加され、ID はその試行の後に続きます。記録済みのものは変わりません。部品と試行手順はキャンペーンと同じでなければなりません。</translation>
    </message>
    <message numerus="yes">
        <source>The plan&apos;s trials are added to the campaign of &apos;%1&apos; after its %n trial(s), their ids continuing; nothing recorded changes.</source>
        <translation>
            <numerusform>計画の試行は「%1」のキャンペーンの %n 件の試行の後に追加され、ID はその続きになります。記録済みのものは変わりません。</numerusform>
        </translation>
    </message>
    <message>
        <source>&apos;%1&apos; cannot be continued: %2</source>
        <translation>「%1」は続けられません: %2</translation>
    </message>
    <message>
        <source>Cannot continue the dataset &apos;%1&apos;: %2</source>
        <translation>データセット「%1」を続けられません: %2</translation>
    </message>
    <message>
        <source>Collection: dataset &apos;%1&apos; not continued: %2</source>
        <translation>収集: データセット「%1」は続けられませんでした: %2</translation>
    </message>
</context>
<context>
    <name>snapid::studio::CollectionRunPage</name>
    <message>
        <source>Run</source>
        <translation>実行</translation>
    </message>
    <message>
        <source>Each trial: the move to its offset start pose, the insertion, the automatic stop, then your confirmation of the outcome.</source>
        <translation>各試行：オフセットした開始姿勢への移動、挿入、自動停止、そして結果の確認をオペレータが行います。</translation>
    </message>
    <message>
        <source>Start each insertion automatically</source>
        <translation>各挿入を自動で開始</translation>
    </message>
    <message>
        <source>Reset the part automatically (virtual cell)</source>
        <translation>部品を自動でリセット（仮想セル）</translation>
    </message>
    <message>
        <source>Insert</source>
        <translation>挿入</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>オペレータ</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>完了</translation>
    </message>
    <message>
        <source>No</source>
        <translation>いいえ</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>結果</translation>
    </message>
    <message>
        <source>Success: seated</source>
        <translation>成功：嵌合した</translation>
    </message>
    <message>
        <source>Failure: not seated</source>
        <translation>失敗：嵌合していない</translation>
    </message>
    <message>
        <source>Note (optional), stored with the trial</source>
        <translation>メモ（任意）、試行と一緒に保存されます</translation>
    </message>
    <message>
        <source>Confirm &amp;&amp; next</source>
        <translation>確定して次へ</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>一時停止</translation>
    </message>
    <message>
        <source>Skip</source>
        <translation>スキップ</translation>
    </message>
    <message>
        <source>Leave this trial out (a resume does not offer it again)</source>
        <translation>この試行を除外します（再開時にも再び提示されません）</translation>
    </message>
    <message>
        <source>Redo last</source>
        <translation>直前をやり直す</translation>
    </message>
    <message>
        <source>Remove the last recorded trial and run it again under its id</source>
        <translation>最後に記録した試行を削除し、同じ ID で再実行します</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <source>Stop the campaign; what is recorded is kept and it can be resumed</source>
        <translation>キャンペーンを停止します：記録済みのデータは保持され、再開できます</translation>
    </message>
    <message>
        <source>Collection: %1</source>
        <translation>データ収集：%1</translation>
    </message>
    <message>
        <source>Could not write the campaign: %1</source>
        <translation>キャンペーンを書き込めませんでした：%1</translation>
    </message>
    <message>
        <source>Cannot start the campaign: %1</source>
        <translation>キャンペーンを開始できません：%1</translation>
    </message>
    <message>
        <source>Collection: campaign &apos;%1&apos; in %2</source>
        <translation>データ収集：キャンペーン「%1」（%2）</translation>
    </message>
    <message>
        <source>Pull the assembled part apart and put a new male part in the gripper, then press Done.</source>
        <translation>嵌合した部品を引き離し、新しいオス部品をグリッパに取り付けてから「完了」を押してください。</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>再開</translation>
    </message>
    <message>
        <source>%1 of %2 recorded · %3 skipped · %4 to go</source>
        <translation>%2 件中 %1 件記録 · %3 件スキップ · 残り %4 件</translation>
    </message>
    <message>
        <source>About %1 left (%2 per trial so far)</source>
        <translation>残り約 %1（これまで 1 試行あたり %2）</translation>
    </message>
    <message>
        <source>About %1 left (estimated)</source>
        <translation>残り約 %1（推定）</translation>
    </message>
    <message>
        <source>Trial %1: %2</source>
        <translation>試行 %1：%2</translation>
    </message>
    <message>
        <source>Every trial is recorded or skipped. Press Next for the summary.</source>
        <translation>すべての試行が記録またはスキップされました。「次へ」を押すと概要を表示します。</translation>
    </message>
    <message>
        <source>Collection: campaign &apos;%1&apos; complete</source>
        <translation>データ収集：キャンペーン「%1」完了</translation>
    </message>
    <message>
        <source>Paused. Press Resume to continue with trial %1.</source>
        <translation>一時停止中。「再開」を押すと試行 %1 から続行します。</translation>
    </message>
    <message>
        <source>Reset the part before trial %1.</source>
        <translation>試行 %1 の前に部品をリセットしてください。</translation>
    </message>
    <message>
        <source>Press Insert to run trial %1.</source>
        <translation>「挿入」を押すと試行 %1 を実行します。</translation>
    </message>
    <message>
        <source>The cell is busy or not connected; press Resume to try again.</source>
        <translation>セルが使用中か未接続です。「再開」を押して再試行してください。</translation>
    </message>
    <message>
        <source>Trial %1: moving to the offset start pose and inserting…</source>
        <translation>試行 %1：オフセットした開始姿勢へ移動して挿入中…</translation>
    </message>
    <message>
        <source>Aborted. The recorded trials are kept; the campaign can be resumed later.</source>
        <translation>中止しました。記録済みの試行は保持され、キャンペーンは後で再開できます。</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Collection: trial %1 not recorded: %2</source>
        <translation>データ収集：試行 %1 は記録されませんでした：%2</translation>
    </message>
    <message>
        <source>The trial was not recorded (%1). Press Resume to run it again.</source>
        <translation>試行は記録されませんでした（%1）。「再開」を押すと再実行します。</translation>
    </message>
    <message>
        <source>Trial %1 stopped. Confirm the outcome.</source>
        <translation>試行 %1 が停止しました。結果を確認してください。</translation>
    </message>
    <message>
        <source>Suggested: &lt;b&gt;%1&lt;/b&gt; (%2)</source>
        <translation>推定：&lt;b&gt;%1&lt;/b&gt;（%2）</translation>
    </message>
    <message>
        <source>success</source>
        <translation>成功</translation>
    </message>
    <message>
        <source>failure</source>
        <translation>失敗</translation>
    </message>
    <message>
        <source>No suggestion: %1</source>
        <translation>推定なし：%1</translation>
    </message>
    <message>
        <source>Writing trial %1…</source>
        <translation>試行 %1 を書き込み中…</translation>
    </message>
    <message>
        <source>Collection: trial %1 recorded (%2)</source>
        <translation>データ収集：試行 %1 を記録しました（%2）</translation>
    </message>
    <message>
        <source>Skipping trial %1…</source>
        <translation>試行 %1 をスキップ中…</translation>
    </message>
    <message>
        <source>Collection: trial %1 skipped</source>
        <translation>データ収集：試行 %1 をスキップしました</translation>
    </message>
    <message>
        <source>Removing trial %1 to run it again…</source>
        <translation>再実行のため試行 %1 を削除中…</translation>
    </message>
    <message>
        <source>Collection: trial %1 removed, to be run again</source>
        <translation>データ収集：試行 %1 を削除しました（再実行予定）</translation>
    </message>
    <message>
        <source>Yes</source>
        <translation>はい</translation>
    </message>
    <message>
        <source>Start pose: %1</source>
        <translation>開始姿勢：%1</translation>
    </message>
    <message>
        <source>nominal</source>
        <translation>公称位置</translation>
    </message>
    <message>
        <source>taught, %1</source>
        <translation>ティーチング済み、%1</translation>
    </message>
    <message>
        <source>Trial %1 awaits the confirmation of its outcome</source>
        <translation>試行 %1 は結果の確認待ちです</translation>
    </message>
    <message>
        <source>outcome %1</source>
        <translation>結果は%1</translation>
    </message>
</context>
<context>
    <name>snapid::studio::CollectionSummaryPage</name>
    <message>
        <source>Summary</source>
        <translation>概要</translation>
    </message>
    <message>
        <source>What the campaign recorded and where on the dx–dθz plane.</source>
        <translation>キャンペーンが記録した内容と、dx–dθz 平面上の位置。</translation>
    </message>
    <message>
        <source>Make it the project&apos;s active dataset</source>
        <translation>プロジェクトの有効なデータセットにする</translation>
    </message>
    <message>
        <source>Train…</source>
        <translation>学習…</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;%1&lt;/b&gt;: %2 recorded, %3 skipped, %4 not run, of %5 planned.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;%1&lt;/b&gt;：計画 %5 件のうち %2 件記録、%3 件スキップ、%4 件未実行。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>unlabelled</source>
        <translation>ラベルなし</translation>
    </message>
    <message>
        <source>state 1 (success)</source>
        <translation>状態 1（成功）</translation>
    </message>
    <message>
        <source>state %1</source>
        <translation>状態 %1</translation>
    </message>
    <message>
        <source>Retrain &amp; deploy on the project&apos;s dataset</source>
        <translation>プロジェクトのデータセットで再学習してデプロイ</translation>
    </message>
    <message>
        <source>The retrain workflow is not installed</source>
        <translation>再学習ワークフローがインストールされていません</translation>
    </message>
</context>
<context>
    <name>snapid::studio::CollectionWizard</name>
    <message>
        <source>Collect Data</source>
        <translation>データ収集</translation>
    </message>
    <message>
        <source>no plan or no project</source>
        <translation>計画またはプロジェクトがありません</translation>
    </message>
    <message>
        <source>Stop collecting?</source>
        <translation>収集を中止しますか?</translation>
    </message>
    <message>
        <source>The campaign &apos;%1&apos; has %2 of %3 trials recorded (%4 to run).</source>
        <translation>キャンペーン「%1」は %3 試行中 %2 試行を記録済みです(残り %4)。</translation>
    </message>
    <message>
        <source>Every recorded trial is kept. Cell ▸ Collect Data… offers to resume the campaign.</source>
        <translation>記録済みの試行はすべて保持されます。セル ▸ データ収集… でキャンペーンを再開できます。</translation>
    </message>
    <message>
        <source>Stop and resume later</source>
        <translation>中止して後で再開</translation>
    </message>
    <message>
        <source>Go on collecting</source>
        <translation>収集を続ける</translation>
    </message>
    <message>
        <source>Collection: campaign &apos;%1&apos; stopped by the user with %2 of %3 trials recorded; Cell ▸ Collect Data… offers to resume it.</source>
        <translation>収集: キャンペーン「%1」はユーザーにより中止されました(%3 試行中 %2 試行を記録済み)。セル ▸ データ収集… で再開できます。</translation>
    </message>
    <message numerus="yes">
        <source>Collection: campaign &apos;%1&apos; continued: %n trial(s) planned in all</source>
        <translation>
            <numerusform>収集: キャンペーン「%1」を続けます: 計画は全部で %n 件の試行</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>snapid::studio::CollectionWorkflow</name>
    <message>
        <source>Collect &amp;Data…</source>
        <translation>データ収集(&amp;D)…</translation>
    </message>
    <message>
        <source>Run a guided offset-pattern data-collection campaign on the cell</source>
        <translation>セル上でオフセットパターンによるガイド付きデータ収集キャンペーンを実行します</translation>
    </message>
    <message>
        <source>Resume the campaign?</source>
        <translation>キャンペーンを再開しますか？</translation>
    </message>
    <message>
        <source>The campaign &apos;%1&apos; stopped with %2 of %3 trials recorded (%4 to run).</source>
        <translation>キャンペーン「%1」は %3 試行中 %2 試行を記録した時点で停止しました（残り %4 試行）。</translation>
    </message>
    <message numerus="yes">
        <source>Resume it now? (%n more unfinished campaign(s) in this project.)</source>
        <translation>
            <numerusform>今すぐ再開しますか？（このプロジェクトには未完了のキャンペーンがほかに %n 件あります。）</numerusform>
        </translation>
    </message>
    <message>
        <source>Resume it now? Nothing recorded is lost either way.</source>
        <translation>今すぐ再開しますか？どちらを選んでも記録済みのデータは失われません。</translation>
    </message>
    <message>
        <source>Part supply</source>
        <translation>部品の供給</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>完了</translation>
    </message>
    <message>
        <source>Yes</source>
        <translation>はい</translation>
    </message>
    <message>
        <source>No</source>
        <translation>いいえ</translation>
    </message>
</context>
<context>
    <name>snapid::studio::FtPlotDock</name>
    <message>
        <source>F/T plot</source>
        <translation>力覚プロット</translation>
    </message>
</context>
<context>
    <name>snapid::studio::LanguageMenu</name>
    <message>
        <source>Language</source>
        <translation>言語</translation>
    </message>
    <message>
        <source>SnapID Studio keeps its current language.</source>
        <translation>SnapID Studio は現在の言語のままです。</translation>
    </message>
    <message>
        <source>The new language applies the next time SnapID Studio starts.</source>
        <translation>新しい言語は SnapID Studio の次回起動時に適用されます。</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>言語(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;System (%1)</source>
        <translation>システム(&amp;S)（%1）</translation>
    </message>
    <message>
        <source>Follows the desktop&apos;s language</source>
        <translation>デスクトップの言語に従います</translation>
    </message>
</context>
<context>
    <name>snapid::studio::MainWindow</name>
    <message>
        <source>Cannot connect the cell</source>
        <translation>セルに接続できません</translation>
    </message>
    <message>
        <source>Connecting to the cell &apos;%1&apos;…</source>
        <translation>セル「%1」に接続中…</translation>
    </message>
    <message>
        <source>SnapID Studio — %1</source>
        <translation>SnapID Studio — %1</translation>
    </message>
    <message>
        <source>SnapID Studio</source>
        <translation>SnapID Studio</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近使ったプロジェクト(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>編集(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Cell</source>
        <translation>セル(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Model</source>
        <translation>モデル(&amp;M)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>ヘルプ(&amp;H)</translation>
    </message>
    <message>
        <source>Main toolbar</source>
        <translation>メインツールバー</translation>
    </message>
    <message>
        <source>&amp;New Project…</source>
        <translation>新規プロジェクト(&amp;N)…</translation>
    </message>
    <message>
        <source>&amp;Open Project…</source>
        <translation>プロジェクトを開く(&amp;O)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>終了(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>元に戻す(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>やり直し(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Run One Trial</source>
        <translation>試行を 1 回実行(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Stop</source>
        <translation>停止(&amp;S)</translation>
    </message>
    <message>
        <source>Stops the robot now (Esc)</source>
        <translation>ロボットを直ちに停止します (Esc)</translation>
    </message>
    <message>
        <source>&amp;Acknowledge Safety Stop</source>
        <translation>安全停止を解除(&amp;A)</translation>
    </message>
    <message>
        <source>Clears a latched safety stop so that the arm may move again</source>
        <translation>ラッチされた安全停止を解除し、アームが再び動けるようにします</translation>
    </message>
    <message>
        <source>&amp;Virtual Cell</source>
        <translation>仮想セル(&amp;V)</translation>
    </message>
    <message>
        <source>The simulated UR3 and FT300 (always available)</source>
        <translation>シミュレーションの UR3 と FT300（常に利用可能）</translation>
    </message>
    <message>
        <source>Cell &amp;Description…</source>
        <translation>セル記述(&amp;D)…</translation>
    </message>
    <message>
        <source>Opens a cell description: a UR3 with its FT300, real or emulated (resources/cells/emulated.json for `snapid emulate ur3`)</source>
        <translation>セル記述を開きます：FT300 付きの UR3、実機またはエミュレータ（`snapid emulate ur3` には resources/cells/emulated.json）</translation>
    </message>
    <message>
        <source>Recent C&amp;ells</source>
        <translation>最近使ったセル(&amp;E)</translation>
    </message>
    <message>
        <source>Reset &amp;Layout</source>
        <translation>レイアウトをリセット(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;About SnapID Studio</source>
        <translation>SnapID Studio について(&amp;A)</translation>
    </message>
    <message>
        <source>The cell the Studio drives</source>
        <translation>Studio が操作するセル</translation>
    </message>
    <message>
        <source>Cannot open the project</source>
        <translation>プロジェクトを開けません</translation>
    </message>
    <message>
        <source>Cannot create the project</source>
        <translation>プロジェクトを作成できません</translation>
    </message>
    <message>
        <source>Cannot read the dataset</source>
        <translation>データセットを読み込めません</translation>
    </message>
    <message>
        <source>Cannot read the model</source>
        <translation>モデルを読み込めません</translation>
    </message>
    <message>
        <source>Cannot save the project</source>
        <translation>プロジェクトを保存できません</translation>
    </message>
    <message>
        <source>No recent projects</source>
        <translation>最近使ったプロジェクトはありません</translation>
    </message>
    <message>
        <source>Open a project folder</source>
        <translation>プロジェクトフォルダを開く</translation>
    </message>
    <message>
        <source>About SnapID Studio</source>
        <translation>SnapID Studio について</translation>
    </message>
    <message>
        <source>SnapID Studio %1
Snap-fit assembly error identification and recovery.</source>
        <translation>SnapID Studio %1
スナップフィット嵌合の誤差同定と回復動作。</translation>
    </message>
    <message>
        <source>Cannot change the cell</source>
        <translation>セルを変更できません</translation>
    </message>
    <message>
        <source>A trial is running or a cell is connecting: stop it first</source>
        <translation>試行の実行中またはセルの接続中です：先に停止してください</translation>
    </message>
    <message>
        <source>Cannot open the cell description</source>
        <translation>セル記述を開けません</translation>
    </message>
    <message>
        <source>Open a Cell Description</source>
        <translation>セル記述を開く</translation>
    </message>
    <message>
        <source>Cell descriptions (*.json);;All files (*)</source>
        <translation>セル記述 (*.json);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（なし）</translation>
    </message>
    <message>
        <source>Virtual cell</source>
        <translation>仮想セル</translation>
    </message>
    <message>
        <source>Cell description…</source>
        <translation>セル記述…</translation>
    </message>
    <message>
        <source>Opens a cell description file (a UR3 and its FT300, real or emulated)</source>
        <translation>セル記述ファイルを開きます（UR3 とその FT300、実機またはエミュレータ）</translation>
    </message>
    <message>
        <source>Cell &apos;%1&apos; connected: %2</source>
        <translation>セル「%1」に接続しました：%2</translation>
    </message>
    <message>
        <source>The trial failed</source>
        <translation>試行に失敗しました</translation>
    </message>
    <message>
        <source>Trial %1: %2</source>
        <translation>試行 %1：%2</translation>
    </message>
    <message>
        <source>Quit during a motion</source>
        <translation>動作中の終了</translation>
    </message>
    <message>
        <source>The arm of %1 is moving. Stop it and quit?</source>
        <translation>%1 のアームが動作中です。停止して終了しますか？</translation>
    </message>
    <message>
        <source>The arm stops now; the run log records the run as stopped with what was done, and the collection keeps every trial already recorded (the campaign resumes later).</source>
        <translation>アームは直ちに停止します。実行ログには実行済みの内容とともに「停止」と記録され、データ収集では記録済みの試行はすべて保持されます（キャンペーンは後で再開できます）。</translation>
    </message>
    <message>
        <source>Stop the Arm and Quit</source>
        <translation>アームを停止して終了</translation>
    </message>
    <message>
        <source>The stopped job is still ending: acknowledge once the arm is at rest</source>
        <translation>停止したジョブはまだ終了処理中です。アームが静止してから確認してください</translation>
    </message>
    <message>
        <source>A safety stop is latched: acknowledge it (status bar) before the arm moves again</source>
        <translation>安全停止がラッチされています。アームを再び動かす前に（ステータスバーで）確認してください</translation>
    </message>
    <message>
        <source>The folder %1 is not empty. Choose an empty folder, or type the name of a new one.</source>
        <translation>フォルダ %1 は空ではありません。空のフォルダを選ぶか、新しいフォルダの名前を入力してください。</translation>
    </message>
    <message>
        <source>New project: an empty or a new folder</source>
        <translation>新規プロジェクト：空のフォルダまたは新しいフォルダ</translation>
    </message>
    <message>
        <source>the Studio got SIGTERM before the confirmation</source>
        <translation>確認の前に Studio が SIGTERM を受けました</translation>
    </message>
    <message>
        <source>confirmed when the Studio was closed</source>
        <translation>Studio を閉じる際に確認されました</translation>
    </message>
    <message>
        <source>Quit with a trial to confirm</source>
        <translation>確認待ちの試行がある状態で終了</translation>
    </message>
    <message>
        <source>%1. Record it and quit?</source>
        <translation>%1。記録して終了しますか?</translation>
    </message>
    <message>
        <source>The trial is written to the dataset with the outcome selected in the collection wizard, its note saying it was confirmed on closing; the campaign resumes with the next trial.</source>
        <translation>試行は収集ウィザードで選択された結果でデータセットに書き込まれ、メモには終了時に確認されたことが記されます。キャンペーンは次の試行から再開されます。</translation>
    </message>
    <message>
        <source>Record the Trial and Quit</source>
        <translation>試行を記録して終了</translation>
    </message>
    <message>
        <source>SnapID Studio %1 started</source>
        <translation>SnapID Studio %1 を起動しました</translation>
    </message>
    <message>
        <source>Cell: the virtual cell</source>
        <translation>セル: 仮想セル</translation>
    </message>
    <message>
        <source>Stop: the arm was told to stop</source>
        <translation>停止: アームに停止を指示しました</translation>
    </message>
    <message>
        <source>A trial is already running</source>
        <translation>試行はすでに実行中です</translation>
    </message>
    <message>
        <source>Trial %1 started at dx %2 mm, dθz %3°</source>
        <translation>試行 %1 を dx %2 mm、dθz %3° で開始しました</translation>
    </message>
    <message>
        <source>Safety stop acknowledged by the user: %1</source>
        <translation>ユーザーが安全停止を解除しました: %1</translation>
    </message>
    <message>
        <source>Trial %1 stopped: %2</source>
        <translation>試行 %1 が停止しました: %2</translation>
    </message>
    <message>
        <source>Cell: opening &apos;%1&apos; (%2)</source>
        <translation>セル: 「%1」を開いています（%2）</translation>
    </message>
    <message>
        <source>Trial %1: %2, state %3</source>
        <translation>試行 %1: %2、状態 %3</translation>
    </message>
    <message>
        <source>unlabelled</source>
        <translation>ラベルなし</translation>
    </message>
    <message>
        <source>Closing: %1; the arm is stopped first</source>
        <translation>終了: %1。先にアームを停止します</translation>
    </message>
    <message>
        <source>Closing: %1 - written first (%2)</source>
        <translation>終了: %1 を先に書き込みます（%2）</translation>
    </message>
    <message>
        <source>Opened project &apos;%1&apos; (%2)</source>
        <translation>プロジェクト「%1」を開きました（%2）</translation>
    </message>
    <message>
        <source>Dataset &apos;%1&apos;: %2 trials</source>
        <translation>データセット「%1」: %2 試行</translation>
    </message>
    <message>
        <source>Folders (*)</source>
        <translation>フォルダ (*)</translation>
    </message>
    <message>
        <source>New folder:</source>
        <translation>新しいフォルダ：</translation>
    </message>
    <message>
        <source>Create Project</source>
        <translation>プロジェクトを作成</translation>
    </message>
    <message>
        <source>Runs one insertion on the open cell at a random offset of the paper&apos;s grid, to watch the cell; the trial is not recorded (Collect Data records trials) (%1)</source>
        <translation>論文の格子からランダムに選んだオフセットで、開いているセル上で挿入を 1 回実行します。セルの様子を見るためのもので、試行は記録されません（試行の記録はデータ収集で行います）（%1）</translation>
    </message>
</context>
<context>
    <name>snapid::studio::MessageLog</name>
    <message>
        <source>debug</source>
        <translation>デバッグ</translation>
    </message>
    <message>
        <source>info</source>
        <translation>情報</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>critical</source>
        <translation>重大</translation>
    </message>
    <message>
        <source>fatal</source>
        <translation>致命的</translation>
    </message>
</context>
<context>
    <name>snapid::studio::MessageLogDock</name>
    <message>
        <source>Messages</source>
        <translation>メッセージ</translation>
    </message>
</context>
<context>
    <name>snapid::studio::ModelRegistryPanel</name>
    <message>
        <source>● v%1 (active)</source>
        <translation>● v%1（有効）</translation>
    </message>
    <message>
        <source>v%1</source>
        <translation>v%1</translation>
    </message>
    <message>
        <source>not validated</source>
        <translation>未検証</translation>
    </message>
    <message>
        <source>No model deployed yet: Model ▸ Retrain &amp; Deploy trains and deploys one.</source>
        <translation>まだモデルがデプロイされていません：モデル ▸ 再学習してデプロイ で学習・デプロイできます。</translation>
    </message>
    <message numerus="yes">
        <source>%n version(s).</source>
        <translation>
            <numerusform>%n 個のバージョン。</numerusform>
        </translation>
    </message>
    <message>
        <source>Version</source>
        <translation>バージョン</translation>
    </message>
    <message>
        <source>Deployed (UTC)</source>
        <translation>デプロイ日時 (UTC)</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>学習元</translation>
    </message>
    <message>
        <source>Validation</source>
        <translation>検証</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>メモ</translation>
    </message>
    <message>
        <source>Rollback to this version</source>
        <translation>このバージョンにロールバック</translation>
    </message>
    <message>
        <source>Makes the selected version the active model again.</source>
        <translation>選択したバージョンを再び有効なモデルにします。</translation>
    </message>
    <message>
        <source>Set note…</source>
        <translation>メモを設定…</translation>
    </message>
    <message>
        <source>Deploy edited model</source>
        <translation>編集したモデルをデプロイ</translation>
    </message>
    <message>
        <source>Validates the tree editor&apos;s edited model and deploys it through the acceptance gate.</source>
        <translation>決定木エディタで編集したモデルを検証し、受け入れ基準を通してデプロイします。</translation>
    </message>
</context>
<context>
    <name>snapid::studio::OffsetPlaneWidget</name>
    <message>
        <source>dx (mm)</source>
        <translation>dx (mm)</translation>
    </message>
    <message>
        <source>dθz (°)</source>
        <translation>dθz (°)</translation>
    </message>
    <message>
        <source>planned</source>
        <translation>計画</translation>
    </message>
    <message>
        <source>recorded (colour: state)</source>
        <translation>記録済み（色：状態）</translation>
    </message>
    <message>
        <source>skipped</source>
        <translation>スキップ</translation>
    </message>
    <message>
        <source>running</source>
        <translation>実行中</translation>
    </message>
</context>
<context>
    <name>snapid::studio::OperatorPartSupply</name>
    <message>
        <source>Pull the assembled part apart, put a new male part in the gripper, then press Done.</source>
        <translation>嵌合した部品を引き離し、新しいオス部品をグリッパに取り付けてから「完了」を押してください。</translation>
    </message>
    <message>
        <source>Is the part fully snapped in and seated?</source>
        <translation>部品は完全にスナップフィットで嵌合し、着座していますか？</translation>
    </message>
</context>
<context>
    <name>snapid::studio::PartViewerDock</name>
    <message>
        <source>3-D view</source>
        <translation>3D ビュー</translation>
    </message>
    <message>
        <source>3-D view: robot from %1</source>
        <translation>3D ビュー: ロボットを %1 から読み込みました</translation>
    </message>
</context>
<context>
    <name>snapid::studio::RetrainReport</name>
    <message>
        <source>No labelled trials.</source>
        <translation>ラベル付きの試行がありません。</translation>
    </message>
    <message>
        <source>true \ identified</source>
        <translation>真値 \ 同定結果</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>該当なし</translation>
    </message>
    <message>
        <source>Validated by</source>
        <translation>検証方法</translation>
    </message>
    <message>
        <source>Passes the acceptance gate</source>
        <translation>受け入れ基準に合格</translation>
    </message>
    <message>
        <source>Fails the acceptance gate</source>
        <translation>受け入れ基準に不合格</translation>
    </message>
    <message>
        <source>Success rates (Tables 2-4)</source>
        <translation>成功率（表 2～4）</translation>
    </message>
    <message>
        <source>correct</source>
        <translation>正解</translation>
    </message>
    <message>
        <source>rate</source>
        <translation>率</translation>
    </message>
    <message>
        <source>Table 2: assembly only</source>
        <translation>表 2：嵌合のみ</translation>
    </message>
    <message>
        <source>Table 3: probing only</source>
        <translation>表 3：探り動作のみ</translation>
    </message>
    <message>
        <source>Table 4: probing after an uncertain assembly</source>
        <translation>表 4：嵌合が不確かなときに探り動作</translation>
    </message>
    <message>
        <source>Probed %1, improved %2, deteriorated %3.</source>
        <translation>探り動作 %1 件、改善 %2 件、悪化 %3 件。</translation>
    </message>
    <message>
        <source>Tree nodes, eq. (1) accuracy (Table 1)</source>
        <translation>決定木のノード、式 (1) の精度（表 1）</translation>
    </message>
    <message>
        <source>No internal nodes.</source>
        <translation>内部ノードがありません。</translation>
    </message>
    <message>
        <source>Confusion matrix: assembly only</source>
        <translation>混同行列：嵌合のみ</translation>
    </message>
    <message>
        <source>Confusion matrix: with probing</source>
        <translation>混同行列：探り動作あり</translation>
    </message>
    <message>
        <source>Per state and offset (Table 5)</source>
        <translation>状態とオフセットごと（表 5）</translation>
    </message>
    <message>
        <source>state</source>
        <translation>状態</translation>
    </message>
    <message>
        <source>dx (mm)</source>
        <translation>dx (mm)</translation>
    </message>
    <message>
        <source>dθz (°)</source>
        <translation>dθz (°)</translation>
    </message>
    <message>
        <source>trials</source>
        <translation>試行</translation>
    </message>
    <message>
        <source>assembly</source>
        <translation>嵌合</translation>
    </message>
    <message>
        <source>with probing</source>
        <translation>探り動作あり</translation>
    </message>
    <message>
        <source>Changes against the deployed model</source>
        <translation>デプロイ済みモデルとの差分</translation>
    </message>
    <message>
        <source>No model is deployed yet.</source>
        <translation>まだモデルがデプロイされていません。</translation>
    </message>
    <message>
        <source>The trees are the same as the deployed model&apos;s.</source>
        <translation>決定木はデプロイ済みモデルと同じです。</translation>
    </message>
    <message>
        <source>trained</source>
        <translation>学習</translation>
    </message>
    <message>
        <source>edited</source>
        <translation>編集</translation>
    </message>
    <message>
        <source>imported</source>
        <translation>インポート</translation>
    </message>
</context>
<context>
    <name>snapid::studio::RetrainReportPanel</name>
    <message>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <source>Model ▸ Retrain &amp; Deploy trains on the active dataset, validates and deploys.</source>
        <translation>モデル ▸ 再学習してデプロイ：有効なデータセットで学習し、検証してデプロイします。</translation>
    </message>
</context>
<context>
    <name>snapid::studio::RetrainWorkflow</name>
    <message>
        <source>Training the %1 tree: node %2 (%3 nodes done)</source>
        <translation>%1 の決定木を学習中：ノード %2（%3 ノード完了）</translation>
    </message>
    <message>
        <source>minimum %1, no node below %2</source>
        <translation>最小 %1、どのノードも %2 以上</translation>
    </message>
    <message>
        <source>Note of version %1</source>
        <translation>バージョン %1 のメモ</translation>
    </message>
    <message>
        <source>Note:</source>
        <translation>メモ：</translation>
    </message>
    <message>
        <source>Training settings</source>
        <translation>学習設定</translation>
    </message>
    <message>
        <source>Model registry</source>
        <translation>モデルレジストリ</translation>
    </message>
    <message>
        <source>Retrain &amp;&amp; &amp;Deploy</source>
        <translation>再学習してデプロイ(&amp;D)</translation>
    </message>
    <message>
        <source>Train on the active dataset, validate, and deploy when the model passes the acceptance gate (%1)</source>
        <translation>有効なデータセットで学習・検証し、モデルが受け入れ基準（%1）に合格したらデプロイします</translation>
    </message>
    <message>
        <source>Deploy &amp;Edited Model</source>
        <translation>編集したモデルをデプロイ(&amp;E)</translation>
    </message>
    <message>
        <source>Cancel Training</source>
        <translation>学習をキャンセル</translation>
    </message>
    <message>
        <source>&amp;Models…</source>
        <translation>モデル一覧(&amp;M)…</translation>
    </message>
    <message>
        <source>Training &amp;Settings…</source>
        <translation>学習設定(&amp;S)…</translation>
    </message>
    <message>
        <source>No project is open.</source>
        <translation>プロジェクトが開かれていません。</translation>
    </message>
    <message>
        <source>Open a project with an active dataset first.</source>
        <translation>先に有効なデータセットのあるプロジェクトを開いてください。</translation>
    </message>
    <message numerus="yes">
        <source>Trained on &apos;%1&apos; (%n trial(s))</source>
        <translation>
            <numerusform>「%1」で学習（%n 試行）</numerusform>
        </translation>
    </message>
    <message>
        <source>Edited model (tree editor)</source>
        <translation>編集したモデル（決定木エディタ）</translation>
    </message>
    <message>
        <source>Reading the validation dataset</source>
        <translation>検証用データセットを読み込み中</translation>
    </message>
    <message>
        <source>Validating on &apos;%1&apos;</source>
        <translation>「%1」で検証中</translation>
    </message>
    <message>
        <source>Cross-validating</source>
        <translation>交差検証中</translation>
    </message>
    <message>
        <source>Cross-validation fold %1 of %2</source>
        <translation>交差検証 %2 分割中 %1 番目</translation>
    </message>
    <message>
        <source>Training…</source>
        <translation>学習中…</translation>
    </message>
    <message>
        <source>Validating the edited model…</source>
        <translation>編集したモデルを検証中…</translation>
    </message>
    <message>
        <source>Cancelled: nothing was deployed.</source>
        <translation>キャンセルしました：何もデプロイされていません。</translation>
    </message>
    <message>
        <source>no model came out</source>
        <translation>モデルが得られませんでした</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>失敗：%1</translation>
    </message>
    <message>
        <source>The model fails the acceptance gate.</source>
        <translation>モデルは受け入れ基準に不合格です。</translation>
    </message>
    <message>
        <source>Model below the acceptance gate</source>
        <translation>受け入れ基準を下回るモデル</translation>
    </message>
    <message>
        <source>The new model does not pass the acceptance gate (%1): validation success %2 (%3).</source>
        <translation>新しいモデルは受け入れ基準（%1）に合格しません：検証成功率 %2（%3）。</translation>
    </message>
    <message>
        <source>Deploy anyway</source>
        <translation>それでもデプロイ</translation>
    </message>
    <message>
        <source>Keep the current model</source>
        <translation>現在のモデルを維持</translation>
    </message>
    <message>
        <source>Do not deploy</source>
        <translation>デプロイしない</translation>
    </message>
    <message>
        <source>Not deployed: the current model stays active.</source>
        <translation>デプロイしませんでした：現在のモデルが引き続き有効です。</translation>
    </message>
    <message>
        <source>deployed below the acceptance gate</source>
        <translation>受け入れ基準を下回ったままデプロイ</translation>
    </message>
    <message>
        <source>Deploying failed: %1</source>
        <translation>デプロイに失敗しました：%1</translation>
    </message>
    <message>
        <source>Deployed as version %1 (validation success %2).</source>
        <translation>バージョン %1 としてデプロイしました（検証成功率 %2）。</translation>
    </message>
    <message>
        <source>Rollback</source>
        <translation>ロールバック</translation>
    </message>
    <message>
        <source>Make model version %1 the active model again?</source>
        <translation>モデルのバージョン %1 を再び有効なモデルにしますか？</translation>
    </message>
    <message>
        <source>validated on &apos;%1&apos;</source>
        <translation>「%1」で検証</translation>
    </message>
    <message>
        <source>trained on half of the data, validated on the other half</source>
        <translation>データの半分で学習し、残りの半分で検証</translation>
    </message>
    <message>
        <source>t_span %1 s (%2 of %3)</source>
        <translation>t_span %1 秒（%3 件中 %2 件目）</translation>
    </message>
    <message>
        <source>Sweeping t_span…</source>
        <translation>t_span を掃引中…</translation>
    </message>
    <message>
        <source>Sweep cancelled.</source>
        <translation>掃引をキャンセルしました。</translation>
    </message>
    <message>
        <source>The sweep failed: %1</source>
        <translation>掃引に失敗しました：%1</translation>
    </message>
    <message>
        <source>Retrain &amp; Deploy started</source>
        <translation>再学習してデプロイを開始しました</translation>
    </message>
    <message>
        <source>Deploy edited model started</source>
        <translation>編集したモデルのデプロイを開始しました</translation>
    </message>
    <message>
        <source>Retrain &amp; Deploy cancelled: nothing was deployed</source>
        <translation>再学習してデプロイをキャンセルしました: 何もデプロイされていません</translation>
    </message>
    <message>
        <source>Retrain &amp; Deploy failed: %1</source>
        <translation>再学習してデプロイに失敗しました: %1</translation>
    </message>
    <message>
        <source>The new model fails the acceptance gate and was not deployed</source>
        <translation>新しいモデルは受け入れ基準に不合格のため、デプロイされませんでした</translation>
    </message>
    <message>
        <source>A trial is running: the new model takes over when it has finished</source>
        <translation>試行の実行中です: 終了後に新しいモデルに切り替わります</translation>
    </message>
    <message>
        <source>Rolled back: model version %1 is active</source>
        <translation>ロールバックしました: モデルのバージョン %1 が有効です</translation>
    </message>
    <message>
        <source>Recommended t_span: %1 s</source>
        <translation>推奨 t_span: %1 秒</translation>
    </message>
    <message>
        <source>Retrain &amp; Deploy: %1</source>
        <translation>再学習してデプロイ: %1</translation>
    </message>
    <message>
        <source>Cancelling %1</source>
        <translation>%1 をキャンセル中</translation>
    </message>
    <message>
        <source>Deployed model version %1 (%2, validation success %3 % by %4)</source>
        <translation>モデルのバージョン %1 をデプロイしました（%2、検証成功率 %3 %、%4）</translation>
    </message>
    <message>
        <source>Rollback to version %1 failed: %2</source>
        <translation>バージョン %1 へのロールバックに失敗しました: %2</translation>
    </message>
    <message>
        <source>Setting the note of version %1 failed: %2</source>
        <translation>バージョン %1 のメモを設定できませんでした: %2</translation>
    </message>
    <message>
        <source>t_span sweep failed: %1</source>
        <translation>t_span の掃引に失敗しました: %1</translation>
    </message>
    <message>
        <source>Retrain and Deploy</source>
        <translation>再学習してデプロイ</translation>
    </message>
    <message>
        <source>open or create a project first (File menu)</source>
        <translation>先にプロジェクトを開くか作成してください（ファイル メニュー）</translation>
    </message>
    <message>
        <source>the project&apos;s dataset has no trials yet: collect some first (Collect Data)</source>
        <translation>プロジェクトのデータセットにまだ試行がありません。先に試行を収集してください（データ収集）</translation>
    </message>
    <message>
        <source>a training is running: wait for it or cancel it</source>
        <translation>学習を実行中です。終了を待つか、キャンセルしてください</translation>
    </message>
    <message>
        <source>Not available now: %1</source>
        <translation>現在は使用できません: %1</translation>
    </message>
</context>
<context>
    <name>snapid::studio::SafetyStopBar</name>
    <message>
        <source>Stop pressed</source>
        <translation>停止ボタン</translation>
    </message>
    <message>
        <source>force limit</source>
        <translation>力の上限</translation>
    </message>
    <message>
        <source>torque limit</source>
        <translation>トルクの上限</translation>
    </message>
    <message>
        <source>arm fault</source>
        <translation>アームの故障</translation>
    </message>
    <message>
        <source>the arm stopped by itself</source>
        <translation>アームが自ら停止</translation>
    </message>
    <message>
        <source>sensor stalled</source>
        <translation>センサ停止</translation>
    </message>
    <message>
        <source>fault reported</source>
        <translation>故障の報告</translation>
    </message>
    <message>
        <source>Safety stop (%1, %2): %3</source>
        <translation>安全停止（%1、%2）：%3</translation>
    </message>
    <message>
        <source>Safety stop (%1): %2</source>
        <translation>安全停止（%1）：%2</translation>
    </message>
    <message>
        <source>Acknowledge: %1</source>
        <translation>確認：%1</translation>
    </message>
    <message>
        <source>The arm stays stopped until you acknowledge: look at the cell first, then press to let it move again</source>
        <translation>確認するまでアームは停止したままです。まずセルを確認し、押すと再び動かせるようになります</translation>
    </message>
    <message>
        <source>sensor connection lost</source>
        <translation>センサの接続切断</translation>
    </message>
    <message>
        <source>sensor saturated</source>
        <translation>センサの飽和</translation>
    </message>
    <message>
        <source>sensor frames garbled</source>
        <translation>センサのフレーム異常</translation>
    </message>
    <message>
        <source>robot connection lost</source>
        <translation>ロボットの接続切断</translation>
    </message>
    <message>
        <source>protective stop</source>
        <translation>保護停止</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>非常停止</translation>
    </message>
</context>
<context>
    <name>snapid::studio::ScoreScatterDock</name>
    <message>
        <source>Scores</source>
        <translation>スコア</translation>
    </message>
</context>
<context>
    <name>snapid::studio::Screenshot</name>
    <message>
        <source>--view %1: no such view (the views are %2)</source>
        <translation>--view %1：そのようなビューはありません（ビューは %2）</translation>
    </message>
    <message>
        <source>--view %1: the view is hidden in the saved layout</source>
        <translation>--view %1：保存されたレイアウトではこのビューは非表示です</translation>
    </message>
    <message>
        <source>%1: nothing was rendered</source>
        <translation>%1：何も描画されませんでした</translation>
    </message>
    <message>
        <source>the window</source>
        <translation>ウィンドウ</translation>
    </message>
    <message>
        <source>%1: cannot write the PNG (%2)</source>
        <translation>%1：PNG を書き込めません（%2）</translation>
    </message>
</context>
<context>
    <name>snapid::studio::StartChecklist</name>
    <message>
        <source>&lt;b&gt;From a first start to a recovery&lt;/b&gt;, on the virtual cell or a UR3 cell:</source>
        <translation>&lt;b&gt;初回起動から回復動作まで&lt;/b&gt;（仮想セルまたは UR3 セルで）：</translation>
    </message>
    <message>
        <source>1. &lt;b&gt;Project&lt;/b&gt;: create a project in a new folder, or open one.</source>
        <translation>1. &lt;b&gt;プロジェクト&lt;/b&gt;：新しいフォルダにプロジェクトを作成するか、既存のものを開きます。</translation>
    </message>
    <message>
        <source>2. &lt;b&gt;Collect&lt;/b&gt;: a guided campaign inserts at the planned offsets and records each trial into a dataset.</source>
        <translation>2. &lt;b&gt;データ収集&lt;/b&gt;：ガイド付きキャンペーンが計画したオフセットで挿入し、各試行をデータセットに記録します。</translation>
    </message>
    <message>
        <source>3. &lt;b&gt;Train&lt;/b&gt;: Retrain &amp; Deploy trains the model on the dataset, validates it and deploys it when it passes.</source>
        <translation>3. &lt;b&gt;学習&lt;/b&gt;：「再学習してデプロイ」がデータセットでモデルを学習・検証し、合格すればデプロイします。</translation>
    </message>
    <message>
        <source>4. &lt;b&gt;Run&lt;/b&gt;: insert at an offset; the model identifies the error and the recovery follows.</source>
        <translation>4. &lt;b&gt;実行&lt;/b&gt;：オフセットを指定して挿入します。モデルが誤差を同定し、回復動作が続きます。</translation>
    </message>
    <message>
        <source>Getting started</source>
        <translation>はじめに</translation>
    </message>
</context>
<context>
    <name>snapid::studio::StudioCommandLine</name>
    <message>
        <source>SnapID Studio: collect snap-fit insertion data, train and inspect the identification model, and watch the cell live.</source>
        <translation>SnapID Studio：スナップフィット挿入のデータを収集し、同定モデルを学習・検査し、セルをライブで監視します。</translation>
    </message>
    <message>
        <source>Shows this help and exits.</source>
        <translation>このヘルプを表示して終了します。</translation>
    </message>
    <message>
        <source>Shows the version and exits.</source>
        <translation>バージョンを表示して終了します。</translation>
    </message>
    <message>
        <source>Opens the project folder DIR (default: the last project).</source>
        <translation>プロジェクトフォルダ DIR を開きます（既定：前回のプロジェクト）。</translation>
    </message>
    <message>
        <source>DIR</source>
        <translation>DIR</translation>
    </message>
    <message>
        <source>The cell: &apos;virtual&apos; (default) or a cell description FILE.</source>
        <translation>セル：&apos;virtual&apos;（既定）またはセル記述ファイル FILE。</translation>
    </message>
    <message>
        <source>FILE|virtual</source>
        <translation>FILE|virtual</translation>
    </message>
    <message>
        <source>Shows the robot of the URDF FILE in the 3-D view.</source>
        <translation>URDF ファイル FILE のロボットを 3D ビューに表示します。</translation>
    </message>
    <message>
        <source>FILE</source>
        <translation>FILE</translation>
    </message>
    <message>
        <source>Renders the window (or the view named by --view) to the PNG FILE and exits (0 on success).</source>
        <translation>ウィンドウ（または --view で指定したビュー）を PNG ファイル FILE に描画して終了します（成功時は 0）。</translation>
    </message>
    <message>
        <source>With --screenshot: the view to render (trialBrowser, partViewer, ftPlot, scoreScatter, treeEditor, messageLog).</source>
        <translation>--screenshot と併用：描画するビュー（trialBrowser、partViewer、ftPlot、scoreScatter、treeEditor、messageLog）。</translation>
    </message>
    <message>
        <source>NAME</source>
        <translation>NAME</translation>
    </message>
    <message>
        <source>With --screenshot: waits MS milliseconds after the window is shown (default 500).</source>
        <translation>--screenshot と併用：ウィンドウ表示後 MS ミリ秒待ちます（既定 500）。</translation>
    </message>
    <message>
        <source>MS</source>
        <translation>MS</translation>
    </message>
    <message>
        <source>Prints the start-up time once the window is usable and exits.</source>
        <translation>ウィンドウが使用可能になったら起動時間を表示して終了します。</translation>
    </message>
    <message>
        <source>Try &apos;snapid-studio --help&apos;.</source>
        <translation>&apos;snapid-studio --help&apos; を試してください。</translation>
    </message>
    <message>
        <source>no git revision</source>
        <translation>git リビジョンなし</translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation>予期しない引数 &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--cell needs &apos;virtual&apos; or a cell description file</source>
        <translation>--cell には &apos;virtual&apos; またはセル記述ファイルが必要です</translation>
    </message>
    <message>
        <source>--view needs --screenshot FILE</source>
        <translation>--view には --screenshot FILE が必要です</translation>
    </message>
    <message>
        <source>--after: &apos;%1&apos; is not a number of milliseconds</source>
        <translation>--after：&apos;%1&apos; はミリ秒の数値ではありません</translation>
    </message>
    <message>
        <source>The language of this run: &apos;system&apos; or one of %1 (default: the language chosen in the View menu).</source>
        <translation>今回の起動での言語：&apos;system&apos; または %1 のいずれか（既定：表示メニューで選んだ言語）。</translation>
    </message>
    <message>
        <source>CODE</source>
        <translation>CODE</translation>
    </message>
    <message>
        <source>--language: &apos;%1&apos; is not &apos;system&apos; or one of %2</source>
        <translation>--language：&apos;%1&apos; は &apos;system&apos; でも %2 のいずれでもありません</translation>
    </message>
</context>
<context>
    <name>snapid::studio::StudioStatusBar</name>
    <message>
        <source>connected</source>
        <translation>接続済み</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>切断</translation>
    </message>
    <message>
        <source>cell %1 · connecting…</source>
        <translation>セル %1 · 接続中…</translation>
    </message>
    <message>
        <source>virtual cell · robot %1 · sensor %2</source>
        <translation>仮想セル · ロボット %1 · センサ %2</translation>
    </message>
    <message>
        <source>cell %1 · robot %2 %3 · sensor %4</source>
        <translation>セル %1 · ロボット %2 %3 · センサ %4</translation>
    </message>
    <message>
        <source>Robot: %1 · Safety: %2</source>
        <translation>ロボット：%1 · 安全：%2</translation>
    </message>
    <message>
        <source>Sensor: %1 Hz</source>
        <translation>センサ：%1 Hz</translation>
    </message>
    <message>
        <source>Sensor: idle</source>
        <translation>センサ：待機中</translation>
    </message>
    <message>
        <source>Model: none</source>
        <translation>モデル：なし</translation>
    </message>
    <message>
        <source>Model: %1</source>
        <translation>モデル：%1</translation>
    </message>
    <message>
        <source>Limits: |F| %1 N · |T| %2 N m · v %3 mm/s</source>
        <translation>制限：|F| %1 N · |T| %2 N m · v %3 mm/s</translation>
    </message>
    <message>
        <source>Safety limits in force:</source>
        <translation>有効な安全制限：</translation>
    </message>
    <message>
        <source>%1: %2 %3 — %4 (%5)</source>
        <translation>%1: %2 %3 — %4（%5）</translation>
    </message>
</context>
<context>
    <name>snapid::studio::StudioTranslations</name>
    <message>
        <source>Language %1: English, the source language</source>
        <translation>言語 %1: 英語（元の言語）</translation>
    </message>
    <message>
        <source>Language %1: no translation, English</source>
        <translation>言語 %1: 翻訳がないため英語</translation>
    </message>
    <message>
        <source>Language %1: %2</source>
        <translation>言語 %1: %2</translation>
    </message>
</context>
<context>
    <name>snapid::studio::SuggestedOffsetTable</name>
    <message>
        <source>dx (mm)</source>
        <translation>dx (mm)</translation>
    </message>
    <message>
        <source>dθz (°)</source>
        <translation>dθz (°)</translation>
    </message>
    <message>
        <source>Why suggested</source>
        <translation>提案の理由</translation>
    </message>
    <message>
        <source>Why each offset is worth collecting, best first: trials near it the model decided with a small margin (wrongly, or with its phases disagreeing), or a sparsely covered stretch of the success boundary</source>
        <translation>各オフセットを収集する価値がある理由（価値の高い順）: その近くでモデルが小さなマージンで判定した試行（誤判定や、フェーズ間で判定が不一致のものを含む）、または試行がまばらな成功の境界</translation>
    </message>
</context>
<context>
    <name>snapid::studio::TrainingSettingsPanel</name>
    <message>
        <source>Recommended t_span: %1 s, the earliest reaching %2 % (assembly only, %3).</source>
        <translation>推奨 t_span：%1 秒、%2 % に達する最短の値（嵌合のみ、%3）。</translation>
    </message>
    <message>
        <source>No t_span of the sweep reaches %1 % (assembly only, %2).</source>
        <translation>掃引したどの t_span も %1 % に達しません（嵌合のみ、%2）。</translation>
    </message>
    <message>
        <source>Training</source>
        <translation>学習</translation>
    </message>
    <message>
        <source>Assembly t_span:</source>
        <translation>嵌合の t_span：</translation>
    </message>
    <message>
        <source>Probing t_span:</source>
        <translation>探り動作の t_span：</translation>
    </message>
    <message>
        <source>shortest probing phase</source>
        <translation>最短の探り動作区間</translation>
    </message>
    <message>
        <source>fPCA scores per component (p):</source>
        <translation>成分ごとの fPCA スコア数 (p)：</translation>
    </message>
    <message>
        <source>fPCA form:</source>
        <translation>fPCA の形式：</translation>
    </message>
    <message>
        <source>B-spline (smoothed)</source>
        <translation>B スプライン（平滑化）</translation>
    </message>
    <message>
        <source>discretised</source>
        <translation>離散化</translation>
    </message>
    <message>
        <source>B-spline basis size:</source>
        <translation>B スプライン基底の数：</translation>
    </message>
    <message>
        <source>fPCA scope:</source>
        <translation>fPCA の範囲：</translation>
    </message>
    <message>
        <source>per node (Algorithm 1)</source>
        <translation>ノードごと（アルゴリズム 1）</translation>
    </message>
    <message>
        <source>global per phase</source>
        <translation>フェーズごとに全体</translation>
    </message>
    <message>
        <source>Split selection:</source>
        <translation>分割の選択：</translation>
    </message>
    <message>
        <source>stratified k-fold</source>
        <translation>層化 k 分割</translation>
    </message>
    <message>
        <source>leave-one-out (slow)</source>
        <translation>一つ抜き交差検証（低速）</translation>
    </message>
    <message>
        <source>Folds (k):</source>
        <translation>分割数 (k)：</translation>
    </message>
    <message>
        <source>SVM C:</source>
        <translation>SVM の C：</translation>
    </message>
    <message>
        <source>SVM gamma:</source>
        <translation>SVM の gamma：</translation>
    </message>
    <message>
        <source>choose C and gamma by grid search</source>
        <translation>C と gamma をグリッドサーチで選ぶ</translation>
    </message>
    <message>
        <source>Validation</source>
        <translation>検証</translation>
    </message>
    <message>
        <source>Validate on:</source>
        <translation>検証方法：</translation>
    </message>
    <message>
        <source>cross-validation of the training data</source>
        <translation>学習データの交差検証</translation>
    </message>
    <message>
        <source>Acceptance gate</source>
        <translation>受け入れ基準</translation>
    </message>
    <message>
        <source>Minimum validation success:</source>
        <translation>最低検証成功率：</translation>
    </message>
    <message>
        <source>No node below:</source>
        <translation>ノードの下限：</translation>
    </message>
    <message>
        <source>Recommend t_span</source>
        <translation>t_span を推奨</translation>
    </message>
    <message>
        <source>Target success (assembly only):</source>
        <translation>目標成功率（嵌合のみ）：</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <source>Use the recommended t_span</source>
        <translation>推奨 t_span を使う</translation>
    </message>
    <message>
        <source>t_span (s)</source>
        <translation>t_span (秒)</translation>
    </message>
    <message>
        <source>assembly success</source>
        <translation>嵌合の成功率</translation>
    </message>
    <message>
        <source>Restore defaults</source>
        <translation>既定値に戻す</translation>
    </message>
</context>
<context>
    <name>snapid::studio::TreeEditorDock</name>
    <message>
        <source>Decision trees</source>
        <translation>決定木</translation>
    </message>
</context>
<context>
    <name>snapid::studio::TrialBrowserDock</name>
    <message>
        <source>Trials</source>
        <translation>試行</translation>
    </message>
</context>
<context>
    <name>snapid::studio::run::RunPanel</name>
    <message>
        <source>Offset</source>
        <translation>オフセット</translation>
    </message>
    <message>
        <source>Run insertion</source>
        <translation>挿入を実行</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>シミュレーション</translation>
    </message>
    <message>
        <source>Execute…</source>
        <translation>実行…</translation>
    </message>
    <message>
        <source>Add to dataset</source>
        <translation>データセットに追加</translation>
    </message>
    <message>
        <source>Run the recovery plan on the virtual cell and say whether it seats the part there</source>
        <translation>回復動作計画を仮想セル上で実行し、部品が嵌合するかを示します</translation>
    </message>
    <message>
        <source>Run the recovery plan on the cell through the safety envelope (asks first)</source>
        <translation>回復動作計画を安全エンベロープを通してセル上で実行します（事前に確認します）</translation>
    </message>
    <message>
        <source>Append the run&apos;s recorded insertion to the active dataset, labelled by the offset&apos;s sign rule</source>
        <translation>この実行で記録した挿入を、オフセットの符号規則でラベル付けして有効なデータセットに追加します</translation>
    </message>
    <message>
        <source>No decision yet</source>
        <translation>まだ判定がありません</translation>
    </message>
    <message>
        <source>On the virtual cell: the commanded start-pose offset.</source>
        <translation>仮想セルの場合：指令した開始姿勢のオフセット。</translation>
    </message>
    <message>
        <source>On %1: the offset as fixtured (used to label the run and to simulate it).</source>
        <translation>%1 の場合：治具に固定したときのオフセット（実行のラベル付けとシミュレーションに使用）。</translation>
    </message>
    <message>
        <source>Insert at the offset, stop at t_span and identify (Ctrl+Shift+I)</source>
        <translation>オフセットで挿入し、t_span で停止して同定します (Ctrl+Shift+I)</translation>
    </message>
    <message>
        <source>Inserting at dx %1 mm, dθz %2° …</source>
        <translation>dx %1 mm、dθz %2° で挿入中…</translation>
    </message>
    <message>
        <source>State %1? The assembly tree is uncertain — probing …</source>
        <translation>状態 %1？嵌合の決定木が不確かです — 探り動作中…</translation>
    </message>
    <message>
        <source>State %1: %2 — p %3</source>
        <translation>状態 %1：%2 — p %3</translation>
    </message>
    <message>
        <source> (from probing; the assembly tree said %1)</source>
        <translation>（探り動作による。嵌合の決定木の判定は %1）</translation>
    </message>
    <message>
        <source> (uncertain)</source>
        <translation>（不確か）</translation>
    </message>
    <message>
        <source>Plan for state %1: Simulate to try it on the virtual cell, Execute to run it on the cell.</source>
        <translation>状態 %1 の計画：「シミュレーション」で仮想セル上で試し、「実行」でセル上で実行します。</translation>
    </message>
    <message>
        <source>Execute the recovery plan</source>
        <translation>回復動作計画を実行</translation>
    </message>
    <message>
        <source>Run the recovery plan for state %1 on %2?</source>
        <translation>状態 %1 の回復動作計画を %2 で実行しますか？</translation>
    </message>
    <message>
        <source>Plan:
%1

Limits in force (the safety envelope refuses any move outside them; Stop or Esc halts the arm at any time):
%2</source>
        <translation>計画：
%1

有効な制限（安全エンベロープはこれを超える移動をすべて拒否します。停止または Esc でいつでもアームを止められます）：
%2</translation>
    </message>
    <message>
        <source>Execution cancelled: nothing moved.</source>
        <translation>実行をキャンセルしました：何も動いていません。</translation>
    </message>
    <message>
        <source>Run %1 stopped: the arm halted.</source>
        <translation>実行 %1 を停止しました：アームは停止しています。</translation>
    </message>
    <message>
        <source>Run %1 failed: %2</source>
        <translation>実行 %1 に失敗しました：%2</translation>
    </message>
    <message>
        <source>  state %1</source>
        <translation>  状態 %1</translation>
    </message>
    <message>
        <source>  in dataset</source>
        <translation>  データセット内</translation>
    </message>
    <message>
        <source>seed</source>
        <translation>シード</translation>
    </message>
    <message>
        <source>Run %1: %2</source>
        <translation>実行 %1：%2</translation>
    </message>
    <message>
        <source>Run %1: no decision (%2)</source>
        <translation>実行 %1：判定なし（%2）</translation>
    </message>
    <message>
        <source>Earlier run %1 (%2, model %3): %4</source>
        <translation>以前の実行 %1（%2、モデル %3）：%4</translation>
    </message>
    <message>
        <source>none</source>
        <translation>なし</translation>
    </message>
    <message>
        <source>Start pose taught in the collection wizard: %1.</source>
        <translation>データ収集ウィザードで教示した開始姿勢: %1。</translation>
    </message>
    <message>
        <source>Refused, nothing moved: the arm is %1 mm and %2° from where run %3 was identified (tolerance %4 mm, %5°), so its plan would not start where it was made. Run a new insertion.</source>
        <translation>拒否しました（何も動いていません）：アームは実行 %3 を識別した位置から %1 mm、%2° 離れています（許容 %4 mm、%5°）。計画は作成された位置から始まりません。新しい挿入を実行してください。</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>中断</translation>
    </message>
    <message>
        <source>Stopped: the arm halted. %1</source>
        <translation>停止：アームは停止しました。%1</translation>
    </message>
    <message>
        <source>Failed, the arm stopped: %1</source>
        <translation>失敗、アームは停止しました：%1</translation>
    </message>
    <message>
        <source>the Studio ended during this run; its log has no outcome</source>
        <translation>この実行中に Studio が終了しました。ログに結果はありません</translation>
    </message>
    <message>
        <source>running</source>
        <translation>実行中</translation>
    </message>
    <message>
        <source>identified</source>
        <translation>識別済み</translation>
    </message>
    <message>
        <source>simulated</source>
        <translation>シミュレーション済み</translation>
    </message>
    <message>
        <source>executed</source>
        <translation>実行済み</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失敗</translation>
    </message>
    <message>
        <source>discarded</source>
        <translation>破棄</translation>
    </message>
    <message>
        <source>seated</source>
        <translation>はめ込み完了</translation>
    </message>
    <message>
        <source>not seated</source>
        <translation>はまっていない</translation>
    </message>
    <message>
        <source>%1: %2 %3 (%4)</source>
        <translation>%1: %2 %3（%4）</translation>
    </message>
</context>
<context>
    <name>snapid::studio::run::RunSession</name>
    <message>
        <source>Run One Trial</source>
        <translation>試行を 1 回実行</translation>
    </message>
    <message>
        <source>a new insertion</source>
        <translation>新しい挿入</translation>
    </message>
    <message>
        <source>the cell was opened again</source>
        <translation>セルが開き直されました</translation>
    </message>
    <message>
        <source>the arm moved (%1)</source>
        <translation>アームが動きました（%1）</translation>
    </message>
    <message>
        <source>No project: open or create one first.</source>
        <translation>プロジェクトがありません：先に開くか作成してください。</translation>
    </message>
    <message>
        <source>No model: train and deploy one (Model ▸ Retrain &amp; Deploy) first.</source>
        <translation>モデルがありません：先に学習してデプロイしてください（モデル ▸ 再学習してデプロイ）。</translation>
    </message>
    <message>
        <source>The cell is connecting.</source>
        <translation>セルに接続中です。</translation>
    </message>
    <message>
        <source>The cell is not connected.</source>
        <translation>セルが接続されていません。</translation>
    </message>
    <message>
        <source>The cell is busy.</source>
        <translation>セルは使用中です。</translation>
    </message>
    <message>
        <source>The safety stop needs the user&apos;s acknowledgement.</source>
        <translation>安全停止の解除にはユーザーの確認が必要です。</translation>
    </message>
    <message>
        <source>No plan: run an insertion first.</source>
        <translation>計画がありません。まず挿入を実行してください。</translation>
    </message>
    <message>
        <source>Run %1&apos;s plan has been carried out (%2).</source>
        <translation>実行 %1 の計画は実施済みです（%2）。</translation>
    </message>
    <message>
        <source>stopped by the user</source>
        <translation>ユーザーによる停止</translation>
    </message>
    <message>
        <source>Run %1&apos;s plan was discarded: %2 after the decision, so the plan would not start where it was made. Run a new insertion.</source>
        <translation>実行 %1 の計画は破棄されました：判定の後に %2。計画は作成された位置から始まりません。新しい挿入を実行してください。</translation>
    </message>
    <message>
        <source>Simulating the plan on the virtual cell …</source>
        <translation>仮想セル上で計画をシミュレーション中…</translation>
    </message>
    <message>
        <source>Executing the plan on %1 … (Esc stops)</source>
        <translation>%1 で計画を実行中…（Esc で停止）</translation>
    </message>
    <message>
        <source>Simulating the plan on a virtual cell …</source>
        <translation>仮想セルで計画をシミュレーション中…</translation>
    </message>
    <message>
        <source>Simulation stopped: the arm halted.</source>
        <translation>シミュレーションを停止しました：アームは停止しています。</translation>
    </message>
    <message>
        <source>Execution stopped: the arm halted.</source>
        <translation>実行を停止しました：アームは停止しています。</translation>
    </message>
    <message>
        <source>Added to dataset &apos;%1&apos; as trial %2.</source>
        <translation>データセット「%1」に試行 %2 として追加しました。</translation>
    </message>
    <message>
        <source>Run %1: %2</source>
        <translation>実行 %1: %2</translation>
    </message>
    <message>
        <source>Run %1: cannot add to the dataset: %2</source>
        <translation>実行 %1: データセットに追加できません: %2</translation>
    </message>
    <message>
        <source>Run log skipped: %1</source>
        <translation>実行ログをスキップしました: %1</translation>
    </message>
    <message>
        <source>Run %1: insertion at dx %2 mm, dθz %3° (model %4)</source>
        <translation>実行 %1: dx %2 mm、dθz %3° で挿入（モデル %4）</translation>
    </message>
    <message>
        <source>Run %1: the offset as fixtured (dx %2 mm, dθz %3°) is not in state %4&apos;s direction; the replica starts at dx %5 mm, dθz %6°</source>
        <translation>実行 %1: 治具上のオフセット（dx %2 mm、dθz %3°）は状態 %4 の方向にありません。レプリカは dx %5 mm、dθz %6° から始めます</translation>
    </message>
    <message>
        <source>Run %1: simulation failed: %2</source>
        <translation>実行 %1: シミュレーションに失敗しました: %2</translation>
    </message>
    <message>
        <source>Run %1: cannot write its log: %2</source>
        <translation>実行 %1: ログを書き込めません: %2</translation>
    </message>
    <message numerus="yes">
        <source>Simulation: the plan would seat the part on the virtual cell, after %n insertion(s).</source>
        <translation>
            <numerusform>シミュレーション：この計画で仮想セル上の部品は %n 回の挿入で嵌合します。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Simulation: the plan would NOT seat the part on the virtual cell (%n insertion(s)).</source>
        <translation>
            <numerusform>シミュレーション：この計画では仮想セル上の部品は嵌合しません（挿入 %n 回）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Simulation: seated after %n insertion(s) — the plan recovers the part on the virtual cell, where it has now been carried out (run a new insertion to try again).</source>
        <translation>
            <numerusform>シミュレーション：%n 回の挿入で嵌合 — この計画で仮想セル上の部品は回復します。計画は仮想セル上で実行済みです（もう一度試すには新しく挿入を実行してください）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Simulation: not seated after %n insertion(s) — the plan does not recover the part here; it has been carried out (run a new insertion to try again).</source>
        <translation>
            <numerusform>シミュレーション：%n 回の挿入で未嵌合 — この計画ではここで部品は回復しません。計画は実行済みです（もう一度試すには新しく挿入を実行してください）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Executed: seated after %n insertion(s).</source>
        <translation>
            <numerusform>実行結果：%n 回の挿入で嵌合。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Executed: not seated after %n insertion(s).</source>
        <translation>
            <numerusform>実行結果：%n 回の挿入で未嵌合。</numerusform>
        </translation>
    </message>
</context>
</TS>
