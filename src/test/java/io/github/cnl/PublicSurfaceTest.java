package io.github.cnl;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.tngtech.archunit.core.domain.JavaClass;
import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.domain.JavaCodeUnit;
import com.tngtech.archunit.core.domain.JavaField;
import com.tngtech.archunit.core.domain.JavaMember;
import com.tngtech.archunit.core.domain.JavaModifier;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;

/**
 * The public types of cnl, named one by one: a type becomes public only by a decision recorded here.
 * The stable API is what a user calls (README, "Stable API"); the few other public types are public
 * only because another package of cnl uses them, and each says so in its javadoc. The learner's AMAS
 * and agents, the reaching package's fitting machinery and the whole experiment engine behind the
 * command line are package-private.
 */
class PublicSurfaceTest {

    private static final List<String> PACKAGES = List.of("io.github.cnl.amas", "io.github.cnl.core",
            "io.github.cnl.core.model", "io.github.cnl.persist", "io.github.cnl.tasks", "io.github.cnl.tasks.arm",
            "io.github.cnl.reach", "io.github.cnl.tasks.table", "io.github.cnl.tasks.catalog", "io.github.cnl.tasks.chain",
            "io.github.cnl.experiment", "io.github.cnl.studies", "io.github.cnl.figures", "io.github.cnl.cli");

    /**
     * The application packages behind the command line: their public types are public for one
     * another only, and each package's javadoc says so once.
     */
    private static final List<String> APPLICATION_PACKAGES = List.of("experiment", "studies", "figures", "cli");

    /** The stable API (README, "Stable API"). */
    private static final Set<String> STABLE = Set.of(
            // the learner
            "core.ContextLearner", "core.LearnerConfig", "core.LearnerConfig$Builder", "core.PerceptionRanges",
            "core.PredictionError", "core.Exploitation", "core.LearnerSnapshot", "core.ContextSnapshot",
            "core.LearnerStatistics", "core.LearnerListener", "core.SeededRandom", "core.model.UpdateWeighting",
            "core.AnswerMode", "core.Neighbor", "core.model.ArtificialSpread", "core.LearnerOption",
            "core.LearnerOptions",
            // its files
            "persist.LearnerFile", "persist.LearnerFile$Contents", "persist.LearnerFile$Table",
            "persist.InvalidLearnerFileException", "persist.InvalidLearnerFileException$Reason",
            // the task seam
            "tasks.LearningTask", "tasks.Query", "tasks.Answer", "tasks.VectorSource", "tasks.TaskDescription",
            "tasks.DescriptionReader", "tasks.TaskFactory", "tasks.Protocol", "tasks.Protocol$Builder",
            "tasks.Episode", "tasks.EpisodeOutcome", "tasks.EpisodeTrace", "tasks.SampleSummary",
            "tasks.TaskLearner", "tasks.catalog.TaskCatalog",
            // the arms, their goals, error and inverse models
            "tasks.arm.ArmKinematics", "tasks.arm.PlanarArm", "tasks.arm.SpatialArm", "tasks.arm.Point2",
            "tasks.arm.AngleUnit", "tasks.arm.ArmTask", "tasks.arm.InverseKinematicsTask", "tasks.arm.Exploration",
            "tasks.arm.ReachableRegion", "tasks.arm.ReachableZone", "tasks.arm.SpatialReach",
            "tasks.arm.GoalSampling", "tasks.arm.GoalError", "tasks.arm.ArmModel", "tasks.arm.ArmModelFile",
            "tasks.arm.TrainingSet", "tasks.arm.InverseModel", "tasks.arm.LearnerInverseModel",
            "tasks.arm.LearnerInverseModel$Parameters", "tasks.arm.AnswerRule",
            "tasks.arm.NearestNeighborInverseModel", "tasks.arm.DampedLeastSquaresInverseModel",
            "tasks.arm.DampedLeastSquaresInverseModel$Solution", "tasks.arm.KinematicDampedLeastSquares",
            "tasks.arm.JointLimits", "tasks.arm.KinematicTask",
            // robots read from URDF descriptions
            "tasks.chain.UrdfRobot", "tasks.chain.KinematicChain", "tasks.chain.JointType", "tasks.chain.UrdfException",
            "tasks.chain.ChainTask", "tasks.chain.SolveRates",
            // reaching through learnt Jacobians, closed loop
            "reach.Reacher", "reach.Reacher$Builder", "reach.Reacher$JacobianSource",
            "reach.ReachSettings", "reach.ReachSettings$Builder", "reach.FitSettings",
            "reach.ForwardModel", "reach.ForwardModel$Settings", "reach.InverseLearner",
            "reach.JacobianProvider", "reach.LocalJacobian", "reach.ExactJacobian",
            "reach.JacobianExploitation", "reach.ClosedLoop", "reach.ReachResult",
            "reach.World", "reach.ReachableSet", "reach.ReachableShell", "reach.ReacherModel", "reach.ReacherFile",
            // a user's own table
            "tasks.table.DataTable", "tasks.table.CsvTables", "tasks.table.InvalidTableException",
            "tasks.table.TableColumns", "tasks.table.TableTask", "tasks.table.RowOrder", "tasks.table.TableScore",
            "tasks.table.TableSettings",
            "tasks.table.CsvText", "tasks.table.OutputErrors", "tasks.table.ScoreReport", "tasks.table.TableModel",
            "tasks.table.TableModelFile",
            // the command line
            "cli.CnlCommand");

    /** Public because another package of cnl uses them; marked "not part of the stable API". */
    private static final Set<String> INTERNAL = Set.of(
            "amas.Agent", "amas.Amas", "amas.Environment", "amas.ExecutionPolicy", "amas.AgentFailureException",
            "core.ContextState", "core.LearnerState",
            "core.model.LocalModel", "core.model.AffineModelUpdate", "core.model.Cholesky",
            "persist.AtomicFile", "persist.AtomicFile$Content",
            "tasks.arm.Angles");

    /** Public for another application package only (see {@link #APPLICATION_PACKAGES}). */
    private static final Set<String> APPLICATION = Set.of(
            "cli.Cli", "cli.DemoCommand", "cli.ExecutionOptions", "cli.SweepExecution", "experiment.Axis",
            "experiment.Cell", "experiment.CellSummary", "experiment.Columns", "experiment.CsvTable",
            "experiment.DirectoryLock", "experiment.FileErrors", "experiment.EpisodeFunction", "experiment.EpisodeKey",
            "experiment.Grid", "experiment.Grid$Builder", "experiment.ListOption", "experiment.MeanStd",
            "experiment.Measures", "experiment.Measures$Builder", "experiment.Merge", "experiment.Merge$Outcome",
            "experiment.Metric", "experiment.Metric$Kind", "experiment.OutputDirectory", "experiment.OutputPaths",
            "experiment.Plan", "experiment.Plan$Difference", "experiment.PlanFile", "experiment.PlannedEpisode",
            "experiment.Progress", "experiment.Progress$Style", "experiment.Provenance", "experiment.ResultTable",
            "experiment.ResultWriter", "experiment.Row", "experiment.Schema", "experiment.SeedPlan",
            "experiment.ShardSpec", "experiment.Study", "experiment.StudyDirectory", "experiment.SummaryCsv",
            "experiment.Sweep", "experiment.Sweep$Outcome", "experiment.SweepCells", "experiment.SweepCells$Cell",
            "experiment.SweepRunner", "experiment.SweepRunner$RowSink", "experiment.TextTable", "figures.ArmFigure",
            "figures.ArmFigure$Builder", "figures.ComparisonFigures", "figures.ComparisonProtocol",
            "figures.ComparisonRow", "figures.ConfidenceRange", "figures.ContextProjectionFigure",
            "figures.FigureWriter", "figures.PaperFigures", "figures.SnapshotCsv", "figures.SpatialArmFigure",
            "figures.SpatialArmFigure$Builder", "studies.ArmAxes", "studies.ArmPictures",
            "studies.ArmPictures$Picture", "studies.ArmStudies", "studies.RobotFiles", "studies.ArmTaskKind", "studies.BestNeighborhoods",
            "studies.AnswerData", "studies.AnswerMethod", "studies.AnswerMethods",
            "studies.AnswerMethods$Builder", "studies.AnsweredGoals", "studies.EpisodeBudget", "studies.EpisodeParameters",
            "studies.EpisodeParameters$Builder", "studies.EpisodeRun",
            "studies.ExploitationMethod", "studies.LearningEpisode", "studies.LearntModel");

    @Test
    void publicTypes_areExactlyTheStableAndTheMarkedInternalOnes() {
        JavaClasses classes = new ClassFileImporter().withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
                .importPackages(PACKAGES);
        Set<String> actual = new TreeSet<>();
        for (JavaClass c : classes) {
            if (PACKAGES.contains(c.getPackageName()) && isPublic(c)) {
                actual.add(c.getName().substring("io.github.cnl.".length()));
            }
        }
        Set<String> expected = new TreeSet<>(STABLE);
        expected.addAll(INTERNAL);
        expected.addAll(APPLICATION);
        assertEquals(expected, actual);
    }

    @Test
    void applicationPackages_sayInTheirJavadocThatTheyAreNotStableAPI() throws IOException {
        Set<String> unmarked = new TreeSet<>();
        for (String name : APPLICATION_PACKAGES) {
            Path info = Path.of("src/main/java/io/github/cnl", name, "package-info.java");
            if (!Files.readString(info).contains("<b>Not part of the stable API</b>")) {
                unmarked.add(name);
            }
        }
        assertEquals(Set.of(), unmarked);
    }

    @Test
    void internalTypes_sayInTheirJavadocThatTheyAreNotStableAPI() throws IOException {
        Set<String> unmarked = new TreeSet<>();
        for (String type : INTERNAL) {
            if (type.contains("$")) {
                continue;
            }
            Path source = Path.of("src/main/java/io/github/cnl", type.replace('.', '/') + ".java");
            if (!Files.readString(source).contains("<b>Not part of the stable API</b>")) {
                unmarked.add(type);
            }
        }
        assertEquals(Set.of(), unmarked);
    }

    /**
     * No public or protected member of a public type names a type of cnl that a user cannot reach:
     * a package-private type in a public signature would be API a user can call but not name.
     */
    @Test
    void publicMembersOfPublicTypes_nameOnlyPublicTypesOfCnl() {
        Set<String> leaks = new TreeSet<>();
        for (JavaClass c : new ClassFileImporter()
                .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS).importPackages("io.github.cnl")) {
            if (!isPublic(c)) {
                continue;
            }
            for (JavaMember m : c.getMembers()) {
                Set<JavaModifier> mods = m.getModifiers();
                if (!mods.contains(JavaModifier.PUBLIC) && !(mods.contains(JavaModifier.PROTECTED)
                        && !c.getModifiers().contains(JavaModifier.FINAL))) {
                    continue;
                }
                if (m.getModifiers().contains(JavaModifier.SYNTHETIC)) {
                    continue;
                }
                for (JavaClass t : named(m)) {
                    if (t.getPackageName().startsWith("io.github.cnl") && !isPublic(t)) {
                        leaks.add(m.getFullName() + " names " + t.getName());
                    }
                }
            }
        }
        assertEquals("", String.join("\n", leaks));
    }

    /** The raw types a member's signature names: its type, return type, parameters, exceptions. */
    private static List<JavaClass> named(JavaMember m) {
        List<JavaClass> types = new ArrayList<>();
        if (m instanceof JavaField f) {
            types.add(f.getRawType());
            types.addAll(f.getType().getAllInvolvedRawTypes());
        } else if (m instanceof JavaCodeUnit u) {
            types.add(u.getRawReturnType());
            types.addAll(u.getReturnType().getAllInvolvedRawTypes());
            types.addAll(u.getRawParameterTypes());
            u.getParameterTypes().forEach(p -> types.addAll(p.getAllInvolvedRawTypes()));
            types.addAll(u.getExceptionTypes());
        }
        return types;
    }

    /** Public, and so are all its enclosing classes. */
    private static boolean isPublic(JavaClass c) {
        for (JavaClass k = c; k != null; k = k.getEnclosingClass().orElse(null)) {
            if (!k.getModifiers().contains(JavaModifier.PUBLIC)) {
                return false;
            }
        }
        return true;
    }
}
