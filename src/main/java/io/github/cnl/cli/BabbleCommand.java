package io.github.cnl.cli;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.experiment.DirectoryLock;
import io.github.cnl.experiment.FileErrors;
import io.github.cnl.experiment.OutputPaths;
import io.github.cnl.persist.AtomicFile;
import io.github.cnl.studies.RobotFiles;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.LearningTask;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.arm.ArmKinematics;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.arm.JointLimits;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.tasks.chain.UrdfRobot;
import io.github.cnl.tasks.table.CsvTables;
import io.github.cnl.tasks.table.DataTable;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code cnl babble --task urdf --urdf iiwa14 --samples N --seed S --out samples.csv}: the postures
 * an arm explores and where they put its end effector, as a CSV table (one column per joint, named
 * by the URDF's joint names or theta1..thetan, then x, y[, z]) for {@code cnl learn} or any other
 * tool. The postures are drawn as a run's exploration draws them with the same seed (for a URDF
 * chain uniformly within the joint limits), or read from {@code --postures P.csv} (one column per
 * joint, in chain order, named as the output names them), so that anyone can check the forward
 * kinematics. Every option and the postures file are checked before anything is written: a bad one
 * gives one line on standard error and exit code 2.
 */
@Command(name = "babble", mixinStandardHelpOptions = true, sortOptions = false,
        header = "Write an arm's postures and end-effector positions as a CSV table.",
        description = "Draws --samples postures as a run's exploration does with --seed (a URDF robot: uniformly "
                + "within its joint limits), or reads them from --postures, and writes one row per posture: the joint "
                + "values, then the end effector's x, y[, z] (metres and radians for a URDF robot).")
final class BabbleCommand implements Callable<Integer> {

    /** The most samples one call writes: the table is held in memory before it is written. */
    public static final int MAX_SAMPLES = 1_000_000;

    @Spec
    CommandSpec spec;

    @Option(names = "--task", paramLabel = "TASK",
            description = "urdf (a robot, --urdf), planar or spatial (the equal-segment arms, --joints) "
                    + "(default: ${DEFAULT-VALUE}).")
    String task = ChainTask.URDF;

    @Option(names = "--urdf", paramLabel = "NAME|PATH",
            description = "A bundled robot (iiwa14, panda, ur5e) or a URDF file, with --task urdf.")
    String urdf;

    @Option(names = "--tip", paramLabel = "LINK",
            description = "The chain's tip link (default: the robot's single leaf link).")
    String tip;

    @Option(names = "--joints", paramLabel = "N", description = "The number of joints, with --task planar or spatial.")
    Integer joints;

    @Option(names = "--samples", paramLabel = "N", description = "How many postures to draw, in [1, " + MAX_SAMPLES
            + "].")
    Integer samples;

    @Option(names = "--seed", paramLabel = "SEED", description = "Seed of the postures drawn (default: 0).")
    Long seed;

    @Option(names = "--postures", paramLabel = "P.csv",
            description = "Postures to use instead of drawing them: a CSV table of one column per joint, in chain order.")
    Path postures;

    @Option(names = "--out", required = true, paramLabel = "FILE.csv",
            description = "The table to write (replaced atomically if it exists).")
    Path out;

    /** For picocli. */
    BabbleCommand() {
    }

    /**
     * @return 0 once the table is written, 2 for a bad option or file (one line, nothing written)
     * @throws IOException if the table cannot be written
     */
    @Override
    public Integer call() throws IOException {
        LearningTask learningTask;
        ArmKinematics arm;
        try {
            learningTask = task(task);
            arm = learningTask instanceof ChainTask c ? c.chain() : ((ArmTask) learningTask).arm();
        } catch (IllegalArgumentException e) {
            return UserFiles.refuse(spec, e.getMessage());
        }
        List<String> names = jointNames(learningTask, arm);
        List<double[]> chosen;
        try {
            chosen = postures == null ? drawn(learningTask) : read(names, arm);
        } catch (IllegalArgumentException e) {
            return UserFiles.refuse(spec, e.getMessage());
        } catch (IOException e) {
            return UserFiles.refuse(spec, FileErrors.unreadable("--postures", postures, e));
        }
        Map<String, Path> inputs = new HashMap<>();
        inputs.put("--postures", postures);
        inputs.put("--urdf", urdf == null || UrdfRobot.BUNDLED.contains(urdf) ? null : Path.of(urdf));
        DirectoryLock writing;
        try {
            writing = OutputPaths.claimFile("--out", out, inputs);
        } catch (IllegalArgumentException e) {
            return UserFiles.refuse(spec, e.getMessage());
        }
        List<String> columns = new ArrayList<>(names);
        String[] axes = {"x", "y", "z"};
        for (int i = 0; i < arm.taskDimension(); i++) {
            columns.add(axes[i]);
        }
        List<double[]> rows = new ArrayList<>(chosen.size());
        for (double[] q : chosen) {
            double[] p = arm.position(q);
            double[] row = new double[q.length + p.length];
            System.arraycopy(q, 0, row, 0, q.length);
            System.arraycopy(p, 0, row, q.length, p.length);
            rows.add(row);
        }
        try (writing) {
            AtomicFile.writeString(out, CsvTables.format(DataTable.of(out.toString(), columns, rows)));
        }
        PrintWriter stdout = spec.commandLine().getOut();
        stdout.printf(Locale.ROOT, "%d postures of %s (%d joints) and their end effector, %s%n", rows.size(),
                learningTask instanceof ChainTask c ? c.chain().robot() + " to " + c.chain().tip() : task,
                arm.joints(), postures == null ? "drawn with seed " + (seed == null ? 0 : seed) : "from " + postures);
        stdout.println(Cli.label(out) + out);
        stdout.flush();
        return 0;
    }

    private LearningTask task(String kind) {
        if (ChainTask.URDF.equals(kind)) {
            if (joints != null) {
                throw new IllegalArgumentException("--joints is for --task planar or spatial; a URDF robot's joints"
                        + " are its own");
            }
            return RobotFiles.chainTask(urdf, tip);
        }
        if (urdf != null || tip != null) {
            throw new IllegalArgumentException("--urdf and --tip are for --task urdf, got --task " + kind);
        }
        if (joints == null) {
            throw new IllegalArgumentException("--task " + kind + " needs --joints N");
        }
        if (ArmTask.PLANAR.equals(kind)) {
            return ArmTask.planar(joints);
        }
        if (ArmTask.SPATIAL.equals(kind)) {
            return ArmTask.spatial(joints);
        }
        throw new IllegalArgumentException("--task must be urdf, planar or spatial, got \"" + kind + "\"");
    }

    private static List<String> jointNames(LearningTask learningTask, ArmKinematics arm) {
        if (learningTask instanceof ChainTask c) {
            return c.chain().jointNames();
        }
        List<String> names = new ArrayList<>();
        for (int k = 1; k <= arm.joints(); k++) {
            names.add("theta" + k);
        }
        return names;
    }

    private List<double[]> drawn(LearningTask learningTask) {
        if (samples == null) {
            throw new IllegalArgumentException("give --samples N (postures to draw) or --postures P.csv");
        }
        if (samples < 1 || samples > MAX_SAMPLES) {
            throw new IllegalArgumentException("--samples must be in [1, " + MAX_SAMPLES + "], got " + samples);
        }
        VectorSource source = learningTask.exploration(new SeededRandom(SeededRandom.derive(seed == null ? 0 : seed,
                Episode.EXPLORATION_STREAM)));
        List<double[]> drawn = new ArrayList<>(samples);
        for (int i = 0; i < samples; i++) {
            drawn.add(source.next());
        }
        return drawn;
    }

    private List<double[]> read(List<String> names, ArmKinematics arm) throws IOException {
        if (samples != null || seed != null) {
            throw new IllegalArgumentException("--postures gives the postures: --samples and --seed are for drawing them");
        }
        DataTable table = CsvTables.read(postures);
        if (!table.columns().equals(names)) {
            throw new IllegalArgumentException("--postures " + postures + " must have the columns " + String.join(",", names)
                    + " (one per joint, in chain order), got " + String.join(",", table.columns()));
        }
        if (table.rowCount() == 0) {
            throw new IllegalArgumentException("--postures " + postures + " holds no posture");
        }
        JointLimits limits = arm.limits().orElse(null);
        List<double[]> rows = table.rows();
        if (limits != null) {
            for (int i = 0; i < rows.size(); i++) {
                double[] q = rows.get(i);
                for (int k = 0; k < q.length; k++) {
                    if (q[k] < limits.lower(k) || q[k] > limits.upper(k)) {
                        throw new IllegalArgumentException("--postures " + postures + " row " + (i + 1) + ": "
                                + names.get(k) + " must be within its limits [" + limits.lower(k) + ", "
                                + limits.upper(k) + "], got " + q[k]);
                    }
                }
            }
        }
        return rows;
    }
}
