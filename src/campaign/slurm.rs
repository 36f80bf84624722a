//! The Slurm executor: one job array with a task per member to run (`DIR/slurm/array.sh`), after
//! one job per bed that is not in the cache yet (`DIR/slurm/bed-<member>.sh`, the array depending
//! on them with `--dependency=afterok`), submitted with `sbatch --parsable`; the job ids go into
//! the manifest.
//!
//! Each task runs `ejecta run` as a job step (`srun`), resuming from the member's checkpoint if
//! there is one. A LIGGGHTS member's task is `--ntasks` one-CPU tasks instead: ejecta runs in the
//! batch step and starts the code's MPI ranks as a job step (`run --launcher srun`).
//! `--signal=USR1@<lead>` makes Slurm send SIGUSR1 to the step `<lead>` seconds before the time
//! limit; `ejecta run --checkpoint-signal USR1` then stops with a checkpoint (exit 3) and the task
//! requeues itself (`scontrol requeue`, allowed by `--requeue`), so its next start resumes the
//! run. Bed jobs do the same with `ejecta bed`, which continues a preparation from its
//! checkpoint. The batch shell ignores SIGUSR1, so a warning sent to the whole job
//! (`scancel --full`, `--signal=B:USR1`) does not kill it before it can requeue the task.
//! A LIGGGHTS task asks for the warning on its batch shell alone (`--signal=B:USR1@<lead>`): the
//! shell passes it on to the run, which stops the code and keeps its last restart as the
//! checkpoint (`--checkpoint-every`), and requeues likewise.

use super::{Action, Campaign, CampaignError, State};
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::process::Command;

/// How members are submitted.
#[derive(Clone, Debug)]
pub struct SlurmOptions {
    /// The `ejecta` binary the jobs run (an absolute path visible on the compute nodes).
    pub exe: PathBuf,
    /// Working directory of the jobs (`--chdir`), absolute: where relative paths resolve.
    pub workdir: PathBuf,
    /// CPUs per task, also each run's `--threads`; for LIGGGHTS members, the tasks (MPI ranks,
    /// one CPU each) of each array task's allocation.
    pub cpus_per_task: usize,
    /// Time limit of each task (`--time`, e.g. `1-00:00:00`).
    pub time: String,
    /// Time limit of each bed job (default: `time`).
    pub bed_time: Option<String>,
    /// Partition (`--partition`).
    pub partition: Option<String>,
    /// Account (`--account`).
    pub account: Option<String>,
    /// Seconds before the time limit at which Slurm sends SIGUSR1 (`--signal=USR1@<lead>`).
    pub signal_lead_s: u32,
    /// Most tasks running at once (`--array=…%N`); `None`: no limit.
    pub max_running: Option<usize>,
    /// Wall-clock seconds between a run's checkpoints.
    pub checkpoint_every_s: f64,
    /// Bed cache directory of the jobs (`--beds`); `None`: their default.
    pub beds: Option<PathBuf>,
}

impl Default for SlurmOptions {
    fn default() -> Self {
        Self {
            exe: PathBuf::from("ejecta"),
            workdir: PathBuf::from("."),
            cpus_per_task: 1,
            time: "1-00:00:00".into(),
            bed_time: None,
            partition: None,
            account: None,
            signal_lead_s: 60,
            max_running: None,
            checkpoint_every_s: 60.0,
            beds: None,
        }
    }
}

/// A batch script to write and submit.
#[derive(Clone, Debug, PartialEq)]
pub struct Script {
    /// Where it goes.
    pub path: PathBuf,
    /// Its text.
    pub text: String,
}

/// The scripts of one submission.
#[derive(Clone, Debug, PartialEq)]
pub struct Scripts {
    /// Bed jobs: (recipe hash, script).
    pub beds: Vec<(String, Script)>,
    /// The array job, `None` if no member is to run.
    pub array: Option<Script>,
    /// Member index (into the manifest) of each array task, in task order.
    pub tasks: Vec<usize>,
}

/// A string as one word for bash (single-quoted unless it is plain).
pub fn shell_word(s: &str) -> String {
    if !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || "-_./:=,+@%".contains(c)) {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

fn path_word(p: &Path) -> String {
    shell_word(&p.to_string_lossy())
}

fn header(name: &str, time: &str, opts: &SlurmOptions, output: &Path) -> String {
    let mut h = String::from("#!/bin/bash\n");
    h += &format!("#SBATCH --job-name={}\n", shell_word(name));
    h += &format!("#SBATCH --cpus-per-task={}\n", opts.cpus_per_task.max(1));
    h += &format!("#SBATCH --time={}\n", shell_word(time));
    if let Some(p) = &opts.partition {
        h += &format!("#SBATCH --partition={}\n", shell_word(p));
    }
    if let Some(a) = &opts.account {
        h += &format!("#SBATCH --account={}\n", shell_word(a));
    }
    h += &format!("#SBATCH --signal=USR1@{}\n", opts.signal_lead_s);
    h += "#SBATCH --requeue\n#SBATCH --open-mode=append\n";
    h += &format!("#SBATCH --output={}\n", path_word(output));
    h += &format!("#SBATCH --chdir={}\n", path_word(&opts.workdir));
    h
}

/// After the `#SBATCH` lines: the batch shell ignores the warning signal, so that one sent to the
/// whole job (`scancel --full -s USR1`, `--signal=B:USR1`) does not kill it (bash has no handler
/// for SIGUSR1 and would die of it, so the task would fail instead of requeueing). The run, a
/// job step started by slurmstepd, still gets the signal.
const IGNORE_WARNING: &str =
    "# SIGUSR1 is for the run (a job step); this shell ignores it and requeues on exit 3.\ntrap '' USR1\n";

/// After the run: `code` holds its exit status.
const REQUEUE: &str = r#"if [ "$code" -eq 3 ]; then
    # Stopped with a checkpoint before the time limit (SIGUSR1): queue this task again, and its
    # next start continues from the checkpoint.
    scontrol requeue "$task"
fi
exit "$code"
"#;

/// A run in the batch step (LIGGGHTS, whose ranks are a job step of their own) gets the warning
/// from this shell, which traps it instead of ignoring it.
const FORWARD_WARNING: &str = "# SIGUSR1 reaches only this shell: pass it on to the run.\npid=\ntrap '[ -n \"$pid\" ] && kill -USR1 \"$pid\" 2>/dev/null' USR1\n";

/// Waits for the run started in the background (`$pid`) and sets `code` to its exit status: `wait`
/// returns early, above 128, whenever the trap ran, so it waits again while the run lives.
const WAIT_RUN: &str = r#"pid=$!
while :; do
    wait "$pid"
    code=$?
    kill -0 "$pid" 2>/dev/null || break
done
if [ "$code" -gt 128 ]; then
    # The run ended while the trap ran: its own status, unless this shell has already taken it.
    wait "$pid" 2>/dev/null
    last=$?
    [ "$last" -ne 127 ] && code=$last
fi
"#;

/// The scripts that run the members of `todo` (those not [`Action::Skip`]), after a job for each
/// bed in `beds_to_prepare` (recipe hashes). Paths are made absolute against `opts.workdir`.
pub fn scripts(c: &Campaign, todo: &[(usize, Action)], beds_to_prepare: &[String], opts: &SlurmOptions) -> Scripts {
    let abs = |p: &Path| if p.is_absolute() { p.to_path_buf() } else { opts.workdir.join(p) };
    let dir = abs(&c.dir);
    let slurm = c.dir.join("slurm");
    let logs = dir.join("logs");
    let beds_arg = opts.beds.as_ref().map(|b| format!(" --beds {}", path_word(&abs(b)))).unwrap_or_default();
    let mut beds = Vec::new();
    for recipe in beds_to_prepare {
        let Some(entry) = c.manifest.beds.iter().find(|b| &b.recipe_hash == recipe) else { continue };
        let mut t = header(
            &format!("ejecta-bed-{}", entry.member),
            opts.bed_time.as_deref().unwrap_or(&opts.time),
            opts,
            &logs.join("slurm-bed-%j.log"),
        );
        t += IGNORE_WARNING;
        t += &format!("# The bed (recipe {recipe}) of the members using it, prepared once into the cache.\n");
        t += "task=\"$SLURM_JOB_ID\"\n";
        t += &format!(
            "srun {} bed {}{beds_arg} --threads \"$SLURM_CPUS_PER_TASK\" --checkpoint-signal USR1 --quiet\n",
            path_word(&opts.exe),
            path_word(&dir.join("cases").join(format!("{}.toml", entry.member))),
        );
        t += "code=$?\n";
        t += REQUEUE;
        beds.push((recipe.clone(), Script { path: slurm.join(format!("bed-{}.sh", entry.member)), text: t }));
    }
    let tasks: Vec<usize> = todo.iter().filter(|(_, a)| *a != Action::Skip).map(|(i, _)| *i).collect();
    let array = (!tasks.is_empty()).then(|| {
        let engine = &c.manifest.engine;
        let mut t = header(&format!("ejecta-{}", c.manifest.suite), &opts.time, opts, &logs.join("slurm-%A_%a.log"));
        let limit = opts.max_running.map(|n| format!("%{n}")).unwrap_or_default();
        // The array line after the header's job name (sbatch reads every #SBATCH line before the
        // first command).
        t = t.replacen("#SBATCH --cpus-per-task", &format!("#SBATCH --array=0-{}{limit}\n#SBATCH --cpus-per-task", tasks.len() - 1), 1);
        t += IGNORE_WARNING;
        t += "# One task per member: the member ids, in task order.\nids=(\n";
        for i in &tasks {
            t += &format!("    {}\n", shell_word(&c.manifest.members[*i].id));
        }
        t += ")\n";
        t += "id=\"${ids[$SLURM_ARRAY_TASK_ID]}\"\n";
        t += "task=\"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\"\n";
        t += &format!("campaign={}\n", path_word(&dir));
        t += &format!("run=\"$campaign/runs/$id/{engine}\"\n");
        // Every member resumes from its checkpoint when it has one; a native checkpoint holds
        // its bed, an external code's resume reads it from the cache again.
        let native = engine == "native";
        let resume_beds = if native { "" } else { beds_arg.as_str() };
        t += &format!(
            "if [ -f \"$run/checkpoint.bin\" ]; then\n    args=(run --resume \"$run\"{resume_beds})\nelse\n    \
             args=(run \"$campaign/cases/$id.toml\" --engine {engine} --out \"$run\"{beds_arg})\nfi\n"
        );
        let every = opts.checkpoint_every_s;
        if native {
            t += &format!(
                "srun {} \"${{args[@]}}\" --threads \"$SLURM_CPUS_PER_TASK\" --checkpoint-every {every} --checkpoint-signal USR1 --quiet\n",
                path_word(&opts.exe),
            );
            t += "code=$?\n";
        } else {
            let threads = if engine == "liggghts" {
                // LIGGGHTS' ranks are tasks of the allocation, one CPU each, started by the run
                // itself as a job step (`--launcher srun`); ejecta runs in the batch step.
                t = t.replacen(
                    &format!("#SBATCH --cpus-per-task={}\n", opts.cpus_per_task.max(1)),
                    &format!("#SBATCH --ntasks={}\n#SBATCH --cpus-per-task=1\n", opts.cpus_per_task.max(1)),
                    1,
                );
                "\"$SLURM_NTASKS\" --launcher srun"
            } else {
                // YADE's OpenMP threads run in the batch step, as children of the run.
                "\"$SLURM_CPUS_PER_TASK\""
            };
            // The warning goes to this shell only (`B:`), which passes it on to the run: the run
            // stops the code and keeps its last restart as the checkpoint (the code, signalled
            // as well, would die of it).
            t = t.replacen(
                &format!("#SBATCH --signal=USR1@{}\n", opts.signal_lead_s),
                &format!("#SBATCH --signal=B:USR1@{}\n", opts.signal_lead_s),
                1,
            );
            t += FORWARD_WARNING;
            t += &format!(
                "{} \"${{args[@]}}\" --threads {threads} --checkpoint-every {every} --checkpoint-signal USR1 --quiet &\n",
                path_word(&opts.exe),
            );
            t += WAIT_RUN;
        }
        t += REQUEUE;
        Script { path: slurm.join("array.sh"), text: t }
    });
    Scripts { beds, array, tasks }
}

/// Writes the scripts (executable).
pub fn write_scripts(s: &Scripts) -> Result<(), CampaignError> {
    use std::os::unix::fs::PermissionsExt;
    for sc in s.beds.iter().map(|(_, s)| s).chain(s.array.iter()) {
        let io = |e| CampaignError::Io { path: sc.path.clone(), source: e };
        crate::atomic::write(&sc.path, sc.text.as_bytes()).map_err(io)?;
        std::fs::set_permissions(&sc.path, std::fs::Permissions::from_mode(0o755)).map_err(io)?;
    }
    Ok(())
}

/// The job id `sbatch --parsable` printed (`<id>` or `<id>;<cluster>`).
pub fn parse_job_id(stdout: &str) -> Option<String> {
    let id = stdout.trim().split(';').next()?.trim();
    (!id.is_empty() && id.chars().all(|c| c.is_ascii_digit())).then(|| id.to_string())
}

/// `sbatch --parsable [extra…] script`: the job id.
fn sbatch(sbatch: &Path, extra: &[String], script: &Path) -> Result<String, CampaignError> {
    let out = Command::new(sbatch)
        .arg("--parsable")
        .args(extra)
        .arg(script)
        .output()
        .map_err(|e| CampaignError::Spawn { program: sbatch.to_path_buf(), source: e })?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    if !out.status.success() {
        return Err(CampaignError::Slurm(format!(
            "{} {} failed: {}",
            sbatch.display(),
            script.display(),
            String::from_utf8_lossy(&out.stderr).trim()
        )));
    }
    parse_job_id(&stdout)
        .ok_or_else(|| CampaignError::Slurm(format!("sbatch printed no job id for {}: {stdout:?}", script.display())))
}

/// Job ids (`<job>` and `<array job>_<task>`) of the user's jobs Slurm still holds
/// (`squeue --me -h -r -o %i`).
pub fn active_jobs(squeue: &Path) -> Result<HashSet<String>, CampaignError> {
    let out = Command::new(squeue)
        .args(["--me", "-h", "-r", "-o", "%i"])
        .output()
        .map_err(|e| CampaignError::Spawn { program: squeue.to_path_buf(), source: e })?;
    if !out.status.success() {
        return Err(CampaignError::Slurm(format!(
            "{} failed, so the members already queued are unknown: {}",
            squeue.display(),
            String::from_utf8_lossy(&out.stderr).trim()
        )));
    }
    Ok(String::from_utf8_lossy(&out.stdout).lines().map(|l| l.trim().to_string()).filter(|l| !l.is_empty()).collect())
}

/// Slurm's state (`PENDING`, `RUNNING`, `COMPLETED`, `CANCELLED`, `TIMEOUT`, `FAILED`, ...) of each
/// of the user's jobs the controller still holds, by job id (`<job>` and `<array job>_<task>`):
/// `squeue --me -h -r -t all -o "%i %T"`. Finished jobs stay listed for the cluster's
/// `MinJobAge` (300 s by default); no accounting database (sacct) is needed.
pub fn job_states(squeue: &Path) -> Result<HashMap<String, String>, CampaignError> {
    let out = Command::new(squeue)
        .args(["--me", "-h", "-r", "-t", "all", "-o", "%i %T"])
        .output()
        .map_err(|e| CampaignError::Spawn { program: squeue.to_path_buf(), source: e })?;
    if !out.status.success() {
        return Err(CampaignError::Slurm(format!(
            "{} failed, so the jobs' states are unknown: {}",
            squeue.display(),
            String::from_utf8_lossy(&out.stderr).trim()
        )));
    }
    Ok(parse_job_states(&String::from_utf8_lossy(&out.stdout)))
}

/// `<job id> <state>` lines (squeue's `%i %T`) as a map.
pub fn parse_job_states(text: &str) -> HashMap<String, String> {
    text.lines()
        .filter_map(|l| {
            let mut w = l.split_whitespace();
            Some((w.next()?.to_string(), w.next()?.to_string()))
        })
        .collect()
}

/// Submits the scripts (written first): the bed jobs, then the array depending on them and on the
/// jobs in `after` (bed jobs of an earlier submission still preparing); records the job ids in the
/// manifest (members pending with `<array job>_<task>`) and writes it. Returns the array job's id.
pub fn submit(
    c: &mut Campaign,
    s: &Scripts,
    after: &[String],
    sbatch_bin: &Path,
) -> Result<Option<String>, CampaignError> {
    write_scripts(s)?;
    let logs = c.dir.join("logs");
    std::fs::create_dir_all(&logs).map_err(|e| CampaignError::Io { path: logs, source: e })?;
    let mut bed_jobs: Vec<String> = after.to_vec();
    for (recipe, sc) in &s.beds {
        let id = sbatch(sbatch_bin, &[], &sc.path)?;
        if let Some(b) = c.manifest.beds.iter_mut().find(|b| &b.recipe_hash == recipe) {
            b.job_id = Some(id.clone());
        }
        bed_jobs.push(id);
        c.save()?;
    }
    let Some(array) = &s.array else { return Ok(None) };
    let extra = if bed_jobs.is_empty() { vec![] } else { vec![format!("--dependency=afterok:{}", bed_jobs.join(":"))] };
    let job = sbatch(sbatch_bin, &extra, &array.path)?;
    let now = crate::provenance::utc_now();
    for (k, i) in s.tasks.iter().enumerate() {
        let m = &mut c.manifest.members[*i];
        m.state = State::Pending;
        m.job_id = Some(format!("{job}_{k}"));
        m.attempts += 1;
        m.started_utc = Some(now.clone());
        m.started_unix_s = None;
        m.ended_utc = None;
        m.message = None;
    }
    c.save()?;
    Ok(Some(job))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::Engine;

    fn campaign(tmp: &Path) -> Campaign {
        let base = std::fs::read_to_string("cases/ci/cone90-ps2.toml").unwrap();
        std::fs::write(tmp.join("base.toml"), base).unwrap();
        std::fs::write(
            tmp.join("suite.toml"),
            "version = 1\nname = \"s\"\nbase = \"base.toml\"\n[[axis]]\nkey = \"impact.scatter_point\"\nvalues = [0, 1, 2]\n",
        )
        .unwrap();
        let suite = crate::orchestrate::resolve_suite(tmp.join("suite.toml").to_str().unwrap()).unwrap();
        Campaign::open(&tmp.join("camp"), &suite, "suite.toml", Engine::Native, "slurm").unwrap()
    }

    /// The array script has one task per member to run (skipped members left out), the resources,
    /// the warning signal and requeue, resumes from a checkpoint, and requeues itself on exit 3;
    /// a bed job runs `ejecta bed` on a member's case file.
    #[test]
    fn array_and_bed_scripts() {
        let tmp = tempfile::tempdir().unwrap();
        let c = campaign(tmp.path());
        let opts = SlurmOptions {
            exe: "/opt/ejecta/bin/ejecta".into(),
            workdir: "/home/u/work".into(),
            cpus_per_task: 4,
            time: "02:00:00".into(),
            partition: Some("short".into()),
            account: Some("proj 1".into()),
            max_running: Some(2),
            ..Default::default()
        };
        let todo = [(0, Action::Run), (1, Action::Skip), (2, Action::Resume)];
        let recipe = c.manifest.beds[0].recipe_hash.clone();
        let s = scripts(&c, &todo, std::slice::from_ref(&recipe), &opts);
        assert_eq!(s.tasks, [0, 2]);
        let a = s.array.as_ref().unwrap();
        assert!(a.path.ends_with("camp/slurm/array.sh"));
        let t = &a.text;
        let camp = tmp.path().join("camp");
        for line in [
            "#!/bin/bash\n",
            "#SBATCH --array=0-1%2\n",
            "#SBATCH --cpus-per-task=4\n",
            "#SBATCH --time=02:00:00\n",
            "#SBATCH --partition=short\n",
            "#SBATCH --account='proj 1'\n",
            "#SBATCH --signal=USR1@60\n",
            "#SBATCH --requeue\n",
            "#SBATCH --chdir=/home/u/work\n",
            "    s-0\n    s-2\n)\n",
            "args=(run --resume \"$run\")",
            "args=(run \"$campaign/cases/$id.toml\" --engine native --out \"$run\")",
            "srun /opt/ejecta/bin/ejecta \"${args[@]}\" --threads \"$SLURM_CPUS_PER_TASK\" --checkpoint-every 60 --checkpoint-signal USR1 --quiet\n",
            "scontrol requeue \"$task\"",
            "\ntrap '' USR1\n",
        ] {
            assert!(t.contains(line), "{line:?} missing from\n{t}");
        }
        assert!(t.contains(&format!("campaign={}\n", camp.display())), "{t}");
        assert!(!t.contains("s-1"), "the skipped member has no task");
        // Every #SBATCH line comes before the first command.
        let first_cmd = t.lines().position(|l| !l.starts_with('#')).unwrap();
        assert!(t.lines().skip(first_cmd).all(|l| !l.starts_with("#SBATCH")), "{t}");
        assert_eq!(s.beds.len(), 1);
        let b = &s.beds[0].1.text;
        assert!(
            b.contains(&format!("srun /opt/ejecta/bin/ejecta bed {}/cases/s-0.toml --threads", camp.display())),
            "{b}"
        );
        assert!(
            b.contains("--checkpoint-signal USR1") && b.contains("#SBATCH --signal=USR1@60") && !b.contains("--array")
        );
        assert_eq!(parse_job_id("1234\n"), Some("1234".into()));
        assert_eq!(parse_job_id("1234;cluster\n"), Some("1234".into()));
        assert_eq!(parse_job_id("Submitted batch job 1\n"), None);
        assert_eq!(shell_word("a b'c"), r"'a b'\''c'");
        let states = parse_job_states("12_0 RUNNING\n12_1 PENDING\n7 COMPLETED\n\n");
        assert_eq!(states.len(), 3);
        assert_eq!(states["12_0"], "RUNNING");
        assert_eq!(states["7"], "COMPLETED");
    }

    /// A LIGGGHTS member's task is an allocation of `--ntasks` one-CPU tasks, and the run starts
    /// its ranks in it as a job step (`--launcher srun`); ejecta itself runs in the batch step.
    #[test]
    fn liggghts_members_start_their_ranks_as_a_job_step() {
        let tmp = tempfile::tempdir().unwrap();
        let camp = tmp.path().join("camp");
        let mut c = campaign(tmp.path());
        c.manifest.engine = "liggghts".into();
        let opts = SlurmOptions { exe: "/opt/ejecta/bin/ejecta".into(), cpus_per_task: 2, ..Default::default() };
        let s = scripts(&c, &[(0, Action::Run)], &[], &opts);
        let t = &s.array.as_ref().unwrap().text;
        for line in [
            "#SBATCH --ntasks=2\n#SBATCH --cpus-per-task=1\n",
            "#SBATCH --signal=B:USR1@60\n",
            "    args=(run --resume \"$run\")\n",
            "    args=(run \"$campaign/cases/$id.toml\" --engine liggghts --out \"$run\")\n",
            "\n/opt/ejecta/bin/ejecta \"${args[@]}\" --threads \"$SLURM_NTASKS\" --launcher srun --checkpoint-every 60 --checkpoint-signal USR1 --quiet &\n",
            "run=\"$campaign/runs/$id/liggghts\"\n",
            FORWARD_WARNING,
            WAIT_RUN,
            "scontrol requeue \"$task\"",
        ] {
            assert!(t.contains(line), "{line:?} missing from\n{t}");
        }
        assert!(!t.contains("srun /opt") && !t.contains("--cpus-per-task=2"), "{t}");
        assert!(!t.contains("#SBATCH --signal=USR1"), "the ranks never get the warning: {t}");
        assert!(t.contains(&format!("campaign={}\n", camp.display())), "{t}");
    }

    /// A YADE member's task runs its OpenMP threads in the batch step, as children of the run,
    /// which it starts in the background and passes the warning to; it resumes from a
    /// checkpoint, reading the bed from the cache.
    #[test]
    fn yade_members_take_the_warning_in_the_batch_shell_and_resume() {
        let tmp = tempfile::tempdir().unwrap();
        let mut c = campaign(tmp.path());
        c.manifest.engine = "yade".into();
        let opts = SlurmOptions {
            exe: "/opt/ejecta/bin/ejecta".into(),
            cpus_per_task: 2,
            beds: Some("/data/beds".into()),
            ..Default::default()
        };
        let s = scripts(&c, &[(0, Action::Resume)], &[], &opts);
        let t = &s.array.as_ref().unwrap().text;
        for line in [
            "#SBATCH --cpus-per-task=2\n",
            "#SBATCH --signal=B:USR1@60\n",
            "    args=(run --resume \"$run\" --beds /data/beds)\n",
            "    args=(run \"$campaign/cases/$id.toml\" --engine yade --out \"$run\" --beds /data/beds)\n",
            "\n/opt/ejecta/bin/ejecta \"${args[@]}\" --threads \"$SLURM_CPUS_PER_TASK\" --checkpoint-every 60 --checkpoint-signal USR1 --quiet &\n",
            FORWARD_WARNING,
            WAIT_RUN,
            "scontrol requeue \"$task\"",
        ] {
            assert!(t.contains(line), "{line:?} missing from\n{t}");
        }
        assert!(!t.contains("srun ") && !t.contains("--ntasks") && !t.contains("--launcher"), "{t}");
    }

    /// The batch shell of a LIGGGHTS task passes the warning on to the run it started in the
    /// background and ends with the run's own exit status (3: stopped with a checkpoint), not
    /// with that of its interrupted `wait`.
    #[test]
    fn the_batch_shell_passes_the_warning_on_and_keeps_the_run_s_status() {
        let tmp = tempfile::tempdir().unwrap();
        let ready = tmp.path().join("ready");
        // A stand-in run: it stops with exit 3 a moment after SIGUSR1, as a run writing its
        // checkpoint does.
        let run = "bash -c 'trap \"sleep 0.2; exit 3\" USR1; : > \"$0\"; while :; do sleep 0.02; done'";
        let script = format!(
            "{IGNORE_WARNING}{FORWARD_WARNING}{run} {} &\n{WAIT_RUN}echo \"code=$code\"\n",
            shell_word(&ready.display().to_string())
        );
        let child = Command::new("bash").args(["-c", &script]).stdout(std::process::Stdio::piped()).spawn().unwrap();
        let t0 = std::time::Instant::now();
        while !ready.exists() {
            assert!(t0.elapsed() < std::time::Duration::from_secs(20), "the stand-in run did not start");
            std::thread::sleep(std::time::Duration::from_millis(10));
        }
        let pid = rustix::process::Pid::from_raw(child.id() as i32).unwrap();
        rustix::process::kill_process(pid, rustix::process::Signal::USR1).unwrap();
        let out = child.wait_with_output().unwrap();
        assert!(out.status.success(), "the shell survives the warning: {:?}", out.status);
        assert_eq!(String::from_utf8_lossy(&out.stdout), "code=3\n");
    }

    /// Submitting runs `sbatch --parsable` for the bed, then the array with `--dependency=afterok`
    /// on it, and records the job ids (here with a stand-in sbatch that logs its arguments).
    #[test]
    fn submission_records_job_ids_and_the_dependency() {
        let tmp = tempfile::tempdir().unwrap();
        let mut c = campaign(tmp.path());
        let fake = tmp.path().join("sbatch");
        let log = tmp.path().join("sbatch.log");
        std::fs::write(
            &fake,
            format!(
                "#!/bin/sh\necho \"$@\" >> {}\nn=$(wc -l < {})\necho \"$((100 + n));test\"\n",
                log.display(),
                log.display()
            ),
        )
        .unwrap();
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
        let todo = [(0, Action::Run), (1, Action::Run), (2, Action::Run)];
        let recipe = c.manifest.beds[0].recipe_hash.clone();
        let s = scripts(&c, &todo, &[recipe], &SlurmOptions::default());
        let job = submit(&mut c, &s, &["99".to_string()], &fake).unwrap();
        assert_eq!(job.as_deref(), Some("102"));
        let calls = std::fs::read_to_string(&log).unwrap();
        let lines: Vec<&str> = calls.lines().collect();
        assert!(lines[0].starts_with("--parsable ") && lines[0].ends_with("bed-s-0.sh"), "{calls}");
        assert!(
            lines[1].starts_with("--parsable --dependency=afterok:99:101 ") && lines[1].ends_with("array.sh"),
            "{calls}"
        );
        let m = super::super::read_manifest(&c.dir).unwrap();
        assert_eq!(m.beds[0].job_id.as_deref(), Some("101"));
        let ids: Vec<_> = m.members.iter().map(|m| m.job_id.clone().unwrap()).collect();
        assert_eq!(ids, ["102_0", "102_1", "102_2"]);
        assert!(c.dir.join("slurm/array.sh").exists());
    }
}
