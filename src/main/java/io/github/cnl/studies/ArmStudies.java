package io.github.cnl.studies;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.experiment.Axis;
import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.EpisodeFunction;
import io.github.cnl.experiment.Grid;
import io.github.cnl.experiment.Measures;
import io.github.cnl.experiment.Merge;
import io.github.cnl.experiment.Metric;
import io.github.cnl.experiment.Plan;
import io.github.cnl.experiment.Provenance;
import io.github.cnl.experiment.ResultWriter;
import io.github.cnl.experiment.Schema;
import io.github.cnl.experiment.SeedPlan;
import io.github.cnl.experiment.ShardSpec;
import io.github.cnl.experiment.Study;
import io.github.cnl.experiment.SummaryCsv;
import io.github.cnl.experiment.Sweep;
import io.github.cnl.reach.Reacher;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.EpisodeOutcome;
import io.github.cnl.tasks.EpisodeTrace;
import io.github.cnl.tasks.SampleSummary;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.KinematicTask;
import io.github.cnl.tasks.chain.ChainTask;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.Set;
import java.util.function.DoubleFunction;
import java.util.function.Function;
import java.util.function.UnaryOperator;

/**
 * The two studies of the arm: the sweep of the learner's parameters ({@code episodes.csv},
 * {@code summary.csv}) and the comparison of inverse models ({@code compare.csv}), both run by the
 * one engine ({@link Sweep}, {@link Merge}).
 */
public final class ArmStudies {

    /** The sweep study's name in plan files. */
    public static final String SWEEP = "sweep";
    /** The comparison study's name in plan files. */
    public static final String COMPARE = "compare";

    /**
     * The sweep's metrics, in the columns' order: the goal error's statistics
     * ({@link GoalErrorMetrics}), the learner's counters, the two wall times last.
     */
    public static final List<Metric> SWEEP_METRICS = sweepMetrics();

    /** The learner's counters of a sweep row, in their columns' order. */
    private static final List<String> COUNTERS = List.of("contexts", "endogenous_kept", "endogenous_proposed",
            "mean_neighborhood", "created", "destroyed", "extensions", "good", "bad", "failed_fits");

    private static final Schema SWEEP_SCHEMA = sweepSchema(ArmAxes.EXPLOITATION);

    /** The column of a comparison's row that says which k_N its learner took, empty for a method without one. */
    public static final String LEARNER_NEIGHBORHOOD = "neighborhood";

    private static final List<Metric> COMPARE_METRICS = comparisonMetrics();

    /** The attempts convention of a comparison, one instance so that a registry's schemas are equal. */
    private static final UnaryOperator<Cell> ATTEMPTS_OF_METHOD = ArmStudies::attemptsOfMethod;

    /** The learner's k_N of a comparison's row, one instance so that a registry's schemas are equal. */
    private static final Provenance NEIGHBORHOOD_OF_METHOD = Provenance.derived(LEARNER_NEIGHBORHOOD,
            c -> AnswerMethods.of(c).neighborhood(c));

    private static final Schema COMPARE_SCHEMA = comparisonSchema(ArmAxes.METHOD, ArmAxes.EXPLOITATION);

    /** The closed loop's attempt counts a comparison writes by default. */
    public static final List<Integer> COMPARE_ATTEMPT_COUNTS = List.of(0, 1, 2, 3, 5);

    /** Episodes per cell in the paper. */
    public static final int PAPER_EPISODES = 15;

    private ArmStudies() {
    }

    private static List<Metric> sweepMetrics() {
        List<Metric> m = new ArrayList<>(List.of(Metric.fraction("mean_error"), Metric.fraction("median_error"),
                Metric.fraction("std_error")));
        m.addAll(GoalErrorMetrics.METRICS);
        m.addAll(List.of(Metric.count("contexts"), Metric.count("endogenous_kept"), Metric.count("endogenous_proposed"),
                Metric.real("mean_neighborhood"), Metric.count("created"), Metric.count("destroyed"),
                Metric.count("extensions"), Metric.count("good"), Metric.count("bad"), Metric.count("failed_fits"),
                Metric.wallTime("learning_s"), Metric.wallTime("exploitation_s")));
        return List.copyOf(m);
    }

    private static List<Metric> comparisonMetrics() {
        List<Metric> m = new ArrayList<>(List.of(Metric.fraction(ComparisonEpisode.MEAN_ERROR),
                Metric.fraction(ComparisonEpisode.MEDIAN_ERROR), Metric.fraction(ComparisonEpisode.STD_ERROR)));
        m.addAll(GoalErrorMetrics.METRICS);
        m.addAll(List.of(Metric.wallTime(ComparisonEpisode.TRAIN_S), Metric.wallTime(ComparisonEpisode.QUERY_MS)));
        return List.copyOf(m);
    }

    /** {@return the sweep's schema: the nine axes of a learning episode as columns, and its metrics} */
    public static Schema sweepSchema() {
        return SWEEP_SCHEMA;
    }

    /**
     * {@return the sweep's schema of a registry's exploitations, as {@link #sweepSchema()} but for its
     *     exploitation axis ({@link AnswerMethods#exploitationAxis()}); the schemas of one registry are equal}
     *
     * @param methods the registry
     */
    public static Schema sweepSchema(AnswerMethods methods) {
        return methods == AnswerMethods.builtIn() ? SWEEP_SCHEMA : sweepSchema(methods.exploitationAxis());
    }

    private static Schema sweepSchema(Axis<ExploitationMethod> exploitation) {
        return new Schema(SWEEP, "episodes.csv", List.of(ArmAxes.JOINTS, ArmAxes.ARM_LENGTH, ArmAxes.PRECISION,
                ArmAxes.NEIGHBORHOOD, ArmAxes.ERROR_MARGIN, ArmAxes.ENDOGENOUS_WEIGHT, ArmAxes.TRAIN, ArmAxes.EXPLOIT,
                ArmAxes.GOALS), concat(List.of(ArmAxes.TASK, exploitation, ArmAxes.ATTEMPTS),
                ArmAxes.learnerOptionAxes(), List.of(ArmAxes.URDF, ArmAxes.TIP, ArmAxes.JACOBIANS)),
                SWEEP_METRICS, Schema.EVERY_CELL, concat(List.of(Provenance.of(ArmAxes.TASK),
                        Provenance.of(exploitation), Provenance.of(ArmAxes.ATTEMPTS)), learnerOptionProvenance()));
    }

    /**
     * {@return the comparison's schema of the built-in methods: method, joints, attempts and learning
     *     situations (train) as columns, the rest of the protocol and the learners' values as settings}
     */
    public static Schema comparisonSchema() {
        return COMPARE_SCHEMA;
    }

    /**
     * {@return the comparison's schema of a registry's methods, as {@link #comparisonSchema()} but for
     *     its method axis ({@link AnswerMethods#axis()}); the schemas of one registry are equal}
     *
     * @param methods the registry
     */
    public static Schema comparisonSchema(AnswerMethods methods) {
        return methods == AnswerMethods.builtIn() ? COMPARE_SCHEMA : comparisonSchema(methods.axis(),
                methods.exploitationAxis());
    }

    private static Schema comparisonSchema(Axis<AnswerMethod> method, Axis<ExploitationMethod> exploitation) {
        List<Axis<?>> settings = concat(List.of(ArmAxes.ARM_LENGTH, ArmAxes.PRECISION, ArmAxes.ERROR_MARGIN,
                ArmAxes.ENDOGENOUS_WEIGHT, ArmAxes.EXPLOIT, ArmAxes.GOALS, ArmAxes.BEST_NEIGHBORHOOD, ArmAxes.TASK,
                exploitation), ArmAxes.learnerOptionAxes(), List.of(ArmAxes.URDF, ArmAxes.TIP, ArmAxes.JACOBIANS));
        List<Provenance> provenance = concat(List.of(Provenance.of(ArmAxes.TASK), Provenance.of(exploitation),
                Provenance.of(ArmAxes.PRECISION), NEIGHBORHOOD_OF_METHOD, Provenance.of(ArmAxes.ERROR_MARGIN),
                Provenance.of(ArmAxes.ENDOGENOUS_WEIGHT)), learnerOptionProvenance());
        return new Schema(COMPARE, "compare.csv", List.of(method, ArmAxes.JOINTS, ArmAxes.ATTEMPTS, ArmAxes.TRAIN),
                settings, COMPARE_METRICS, ATTEMPTS_OF_METHOD, provenance);
    }

    /** {@return the sweep study of the built-in exploitations, {@link #sweep(AnswerMethods)}} */
    public static Study sweep() {
        return sweep(AnswerMethods.builtIn());
    }

    /**
     * The sweep study of a registry's exploitations: each episode is run by the cell's exploitation
     * ({@link ExploitationMethod#run}; the paper's is the task-generic {@link Episode} of the cell,
     * {@link #episode}), which also checks the cell. Its output beside {@code episodes.csv} is
     * {@code summary.csv}.
     *
     * @param methods the exploitations its exploitation axis reads ({@link #sweepSchema(AnswerMethods)})
     * @return the study
     */
    public static Study sweep(AnswerMethods methods) {
        Objects.requireNonNull(methods, "methods");
        EpisodeFunction function = new EpisodeFunction() {
            @Override
            public Measures run(Cell cell, long seed) {
                return AnswerMethods.exploitationOf(cell).run(cell, seed);
            }

            @Override
            public void check(Cell cell) {
                checkExploitation(cell, methods);
                episode(cell, 0);
            }
        };
        return new Study(sweepSchema(methods), function, List.of(new SummaryCsv()));
    }

    /**
     * {@return the comparison study of the built-in methods, {@link #comparison(AnswerMethods, ResultWriter)}}
     *
     * @param chart draws the rows beside {@code compare.csv}, or null for none
     */
    public static Study comparison(ResultWriter chart) {
        return comparison(AnswerMethods.builtIn(), chart);
    }

    /**
     * The comparison study of a registry's methods: each episode has the cell's method learn the
     * shared data of its seed and answer its goals ({@link AnswerData}, {@link AnswerMethod#evaluate}).
     *
     * @param methods the methods its method axis reads ({@link #comparisonSchema(AnswerMethods)})
     * @param chart draws the rows beside {@code compare.csv}, or null for none
     * @return the study
     */
    public static Study comparison(AnswerMethods methods, ResultWriter chart) {
        Objects.requireNonNull(methods, "methods");
        EpisodeFunction function = new EpisodeFunction() {
            @Override
            public Measures run(Cell cell, long seed) {
                AnswerData data = AnswerData.of(cell, seed);
                AnsweredGoals a = AnswerMethods.of(cell).evaluate(cell, data);
                return ComparisonEpisode.measures(a.errors(), data.metresPerShare(), a.trainSeconds(),
                        a.queryMillis());
            }

            @Override
            public void check(Cell cell) {
                ExploitationMethod exploitation = AnswerMethods.exploitationOf(cell);
                if (exploitation.learnerRule().isEmpty()) {
                    throw new IllegalArgumentException("--exploitation " + exploitation.name() + " is not read by"
                            + " compare: --method says how each method answers; compare reads --exploitation "
                            + AnswerMethods.names(methods.exploitations().stream()
                                    .filter(e -> e.learnerRule().isPresent()).toList())
                            + ", how the learner methods answer");
                }
                exploitation.check(cell);
                if (!planar(cell)) {
                    kinematicTask(cell);
                }
                checkJacobians(cell);
            }
        };
        return new Study(comparisonSchema(methods), function, chart == null ? List.of() : List.of(chart));
    }

    /**
     * The attempts convention in a comparison: a method that does not execute has one row, at 0
     * attempts, whatever counts the grid lists; one that executes has a row per count k &ge; 1.
     */
    private static Cell attemptsOfMethod(Cell cell) {
        if (!AnswerMethods.of(cell).executes()) {
            return cell.get(ArmAxes.ATTEMPTS) == 0 ? cell : cell.with(ArmAxes.ATTEMPTS, 0);
        }
        return cell.get(ArmAxes.ATTEMPTS) > 0 ? cell : null;
    }

    /**
     * {@return the sweep's measures of a task-generic episode: for a task in metres, from every goal's
     *     error (the solve rates in millimetres need them all)}
     *
     * @param episode the episode of a sweep cell
     */
    static Measures measuresOf(Episode episode) {
        if (!(episode.task() instanceof KinematicTask task) || !task.lengthsInMetres()) {
            return measures(episode.run());
        }
        EpisodeTrace trace = episode.trace();
        EpisodeOutcome o = trace.outcome();
        return measures(trace.errors(), metresPerShare(task), o.learner(), o.learningSeconds(), o.exploitationSeconds());
    }

    /**
     * {@return whether it sets a learner option beyond the paper's parameters (the update's weighting,
     *     the neighbourhood cap): its episode is then {@link #episode} itself}
     *
     * @param cell a cell of the sweep
     */
    public static boolean learnerOptions(Cell cell) {
        return !ArmAxes.LEARNER_OPTIONS.stream().allMatch(o -> o.atDefault(cell));
    }

    /**
     * {@return {@code config} with the cell's {@link ArmAxes#UPDATE_WEIGHTING} and {@link ArmAxes#NEIGHBORHOOD_CAP}}
     *
     * @param config a learner's configuration
     * @param cell a cell of the sweep or of the comparison
     */
    static LearnerConfig withOptions(LearnerConfig config, Cell cell) {
        if (!learnerOptions(cell)) {
            return config;
        }
        LearnerConfig.Builder b = config.toBuilder();
        for (LearnerOptionAxis<?> o : ArmAxes.LEARNER_OPTIONS) {
            b = o.apply(b, cell);
        }
        return b.build();
    }

    private static List<Provenance> learnerOptionProvenance() {
        return ArmAxes.learnerOptionAxes().stream().map(Provenance::of).toList();
    }

    @SafeVarargs
    private static <T> List<T> concat(List<? extends T>... lists) {
        List<T> all = new ArrayList<>();
        for (List<? extends T> l : lists) {
            all.addAll(l);
        }
        return List.copyOf(all);
    }

    private static void checkJacobians(Cell cell) {
        if (cell.get(ArmAxes.JACOBIANS) == Reacher.JacobianSource.CHAIN && planar(cell)) {
            throw new IllegalArgumentException("--jacobians chain fits a chain's structure in 3 task coordinates: it is"
                    + " for --task spatial or urdf, got --task planar");
        }
    }

    private static void checkExploitation(Cell cell, AnswerMethods methods) {
        checkJacobians(cell);
        ExploitationMethod exploitation = AnswerMethods.exploitationOf(cell);
        exploitation.check(cell);
        if (!exploitation.executes() && cell.get(ArmAxes.ATTEMPTS) != 0) {
            List<ExploitationMethod> executing = methods.exploitations().stream().filter(ExploitationMethod::executes)
                    .toList();
            String which = executing.isEmpty() ? "no exploitation executes" : "only " + AnswerMethods.names(executing)
                    + (executing.size() == 1 ? " executes" : " execute");
            throw new IllegalArgumentException("--attempts must be 0 with --exploitation " + exploitation.name()
                    + " (its answer is not executed; " + which + ", in a closed loop of k >= 1 attempts), got "
                    + cell.get(ArmAxes.ATTEMPTS));
        }
    }

    private static boolean planar(Cell cell) {
        return cell.get(ArmAxes.TASK) == ArmTaskKind.PLANAR;
    }

    /**
     * The task-generic episode of a sweep cell: for a planar cell
     * {@link LearningEpisode#episode} of its {@link #parameters}; for a spatial cell the
     * {@link #kinematicTask} with the same learner's values, protocol and seed; either with the cell's
     * {@link ArmAxes#UPDATE_WEIGHTING} and {@link ArmAxes#NEIGHBORHOOD_CAP}.
     *
     * @param cell a cell of the sweep
     * @param seed the episode's seed
     * @return the episode
     * @throws IllegalArgumentException if the cell's values do not make a valid episode (a
     *     spatial arm of fewer than 3 joints, say)
     */
    public static Episode episode(Cell cell, long seed) {
        EpisodeParameters p = parameters(cell, seed);
        if (planar(cell)) {
            Episode e = LearningEpisode.episode(p);
            return learnerOptions(cell) ? new Episode(withOptions(e.learner(), cell), e.task(), e.protocol(),
                    e.seed()) : e;
        }
        KinematicTask task = kinematicTask(cell);
        LearnerConfig config = LearningEpisode.learnerConfig(p).toBuilder().perceptions(task.perceptions())
                .errorMargin(errorMargin(cell, task)).build();
        return new Episode(withOptions(config, cell), task, p.protocol(), seed);
    }

    /**
     * The picture of one learnt planar arm of a sweep row: the row's episode run again, answered
     * by the cell's exploitation ({@link ExploitationMethod#picture}), so that its subtitle's mean goal
     * error is the row's; the subtitle names an exploitation other than the default.
     *
     * @param cell a planar cell of the sweep
     * @param seed the row's seed
     * @return the picture
     * @throws IllegalArgumentException if the cell is not of the planar arm, or its exploitation draws no picture
     */
    public static ArmPictures.Picture picture(Cell cell, long seed) {
        if (!planar(cell)) {
            throw new IllegalArgumentException("the arm picture is of the planar arm, got --task "
                    + ArmAxes.TASK.format(cell.get(ArmAxes.TASK)));
        }
        ExploitationMethod exploitation = AnswerMethods.exploitationOf(cell);
        Object byDefault = cell.schema().axes().get(cell.schema().indexOf(ArmAxes.EXPLOITATION.name())).defaultValue();
        String how = exploitation == byDefault ? "" : "; " + exploitation.name() + " exploitation"
                + (cell.get(ArmAxes.ATTEMPTS) > 0 ? ", " + cell.get(ArmAxes.ATTEMPTS) + " attempts" : "");
        DoubleFunction<String> subtitle = error -> ArmPictures.subtitle(cell.get(ArmAxes.JOINTS),
                cell.get(ArmAxes.PRECISION), cell.get(ArmAxes.NEIGHBORHOOD), cell.get(ArmAxes.TRAIN), error) + how;
        return exploitation.picture(cell, seed, subtitle);
    }

    /**
     * The task of a cell that is not the planar arm's: the spatial arm of its joints and arm length
     * (angles in centiradians, goals uniform in the reachable volume), or the chain of its
     * {@link ArmAxes#URDF} robot to its {@link ArmAxes#TIP} (angles in radians, postures and goals
     * within the joint limits), whose number of movable joints must be the cell's
     * {@link ArmAxes#JOINTS}.
     *
     * @param cell a cell whose {@link ArmAxes#GOALS} is {@code area}
     * @return the task
     * @throws IllegalArgumentException if the cell is of the planar arm, the goals are not
     *     {@code area}, the spatial arm's joints are out of [3, 30], or the robot cannot be read, or
     *     its joints are not the cell's
     */
    public static KinematicTask kinematicTask(Cell cell) {
        ArmTaskKind kind = cell.get(ArmAxes.TASK);
        if (kind == ArmTaskKind.PLANAR) {
            throw new IllegalArgumentException("the planar arm's episodes are the paper's (--task spatial or urdf"
                    + " here)");
        }
        if (cell.get(ArmAxes.GOALS) != GoalSampling.AREA) {
            throw new IllegalArgumentException("--goals radius is for the planar arm only; the goals of --task "
                    + ArmAxes.TASK.format(kind) + " are positions it can reach (--goals area)");
        }
        if (kind == ArmTaskKind.SPATIAL) {
            if (!cell.get(ArmAxes.URDF).isEmpty() || !cell.get(ArmAxes.TIP).isEmpty()) {
                throw new IllegalArgumentException("--urdf and --tip are for --task urdf, got --task spatial");
            }
            return ArmTask.spatial(cell.get(ArmAxes.JOINTS), cell.get(ArmAxes.ARM_LENGTH), AngleUnit.CENTIRADIAN);
        }
        ChainTask chain = RobotFiles.chainTask(cell.get(ArmAxes.URDF), cell.get(ArmAxes.TIP));
        if (chain.chain().joints() != cell.get(ArmAxes.JOINTS)) {
            throw new IllegalArgumentException("--joints must be " + chain.chain().joints() + " with --urdf "
                    + cell.get(ArmAxes.URDF) + " (its movable joints " + chain.chain().jointNames() + "), got "
                    + cell.get(ArmAxes.JOINTS));
        }
        return chain;
    }

    /**
     * {@return the grid with, for {@code --task urdf}, the robot's own number of movable joints and
     *     total length (metres) as its joints and arm length, unless the joints were given (they are then
     *     checked against the robot's by {@link #kinematicTask}), and Jacobians from the chain's
     *     structure ({@link Reacher.JacobianSource#CHAIN}) unless the Jacobians were given}
     *
     * @param grid a grid of the sweep or of the comparison
     * @param given the names of the axes given on the command line
     * @throws IllegalArgumentException if the grid lists the robot with other tasks and no joints,
     *     an arm length is given for the robot, or the robot cannot be read
     *     ({@link RobotFiles#chainTask})
     */
    public static Grid.Builder withRobotValues(Grid.Builder grid, Set<String> given) {
        Grid g = grid.build();
        List<Object> tasks = g.values(ArmAxes.TASK);
        if (!tasks.contains(ArmTaskKind.URDF)) {
            return grid;
        }
        if (tasks.size() > 1) {
            throw new IllegalArgumentException("--task urdf takes no other task in the same run (a robot's joints and"
                    + " length are its own, the arms' are not)");
        }
        if (given.contains(ArmAxes.ARM_LENGTH.name())) {
            throw new IllegalArgumentException("--arm-length is for the arms of equal segments; a robot's length is its"
                    + " own, read from --urdf");
        }
        ChainTask chain = RobotFiles.chainTask((String) g.values(ArmAxes.URDF).get(0),
                (String) g.values(ArmAxes.TIP).get(0));
        grid.values(ArmAxes.ARM_LENGTH, List.of(chain.chain().totalLength()));
        if (!given.contains(ArmAxes.JACOBIANS.name())) {
            grid.values(ArmAxes.JACOBIANS, List.of(Reacher.JacobianSource.CHAIN));
        }
        return given.contains(ArmAxes.JOINTS.name()) ? grid : grid.values(ArmAxes.JOINTS,
                List.of(chain.chain().joints()));
    }

    /**
     * {@return the cell's error margin ε in the unit of the task's angles ({@link KinematicTask#unit}):
     *     the axis is in centiradians, as the arms learn them; a robot's chain learns radians (ε / 100)}
     *
     * @param cell a cell of a task that is not the planar arm's
     * @param task its {@link #kinematicTask}
     */
    static double errorMargin(Cell cell, KinematicTask task) {
        double margin = cell.get(ArmAxes.ERROR_MARGIN);
        return task.unit() == AngleUnit.CENTIRADIAN ? margin
                : task.unit().toUnit(AngleUnit.CENTIRADIAN.toRadians(margin));
    }

    /**
     * {@return the study of a name, of the built-in methods and exploitations, or null for an unknown
     *     name (for {@link Merge})}
     *
     * @param chart draws the comparison's rows, or null
     */
    public static Function<String, Study> byName(ResultWriter chart) {
        return byName(AnswerMethods.builtIn(), chart);
    }

    /**
     * {@return the study of a name, the sweep's of a registry's exploitations and the comparison's of its
     *     methods, or null for an unknown name (for {@link Merge})}
     *
     * @param methods the registry
     * @param chart draws the comparison's rows, or null
     */
    public static Function<String, Study> byName(AnswerMethods methods, ResultWriter chart) {
        Objects.requireNonNull(methods, "methods");
        return name -> switch (name) {
            case SWEEP -> sweep(methods);
            case COMPARE -> comparison(methods, chart);
            default -> null;
        };
    }

    /**
     * The parameters of one learning episode of a sweep cell.
     *
     * @param cell a cell of the sweep
     * @param seed the episode's seed
     * @return the parameters (validated by the arm package too)
     * @throws IllegalArgumentException if the arm package rejects the configuration
     */
    public static EpisodeParameters parameters(Cell cell, long seed) {
        return new EpisodeParameters(cell.get(ArmAxes.JOINTS), cell.get(ArmAxes.ARM_LENGTH),
                cell.get(ArmAxes.PRECISION), cell.get(ArmAxes.NEIGHBORHOOD), cell.get(ArmAxes.ERROR_MARGIN),
                cell.get(ArmAxes.ENDOGENOUS_WEIGHT), cell.get(ArmAxes.TRAIN), cell.get(ArmAxes.EXPLOIT),
                cell.get(ArmAxes.GOALS), seed);
    }

    private static Measures.Builder counters(Measures.Builder b, double[] counters) {
        for (int i = 0; i < counters.length; i++) {
            b.put(COUNTERS.get(i), counters[i]);
        }
        return b;
    }

    /**
     * {@return its values under the sweep's metric names: the goal errors' statistics, the learner's
     *     counters and the two wall times}
     *
     * @param o an episode's outcome
     */
    public static Measures measures(EpisodeOutcome o) {
        Measures.Builder b = Measures.builder().put("mean_error", o.meanError()).put("median_error", o.medianError())
                .put("std_error", o.stdError());
        GoalErrorMetrics.put(b, o.p95Error());
        return learner(b, o.learner(), o.learningSeconds(), o.exploitationSeconds());
    }

    /**
     * {@return the sweep's measures of an episode whose every goal error is known: what an
     *     {@link ExploitationMethod} of one's own gives}
     *
     * @param errors every goal's error, a share of 2L
     * @param metresPerShare the task's 2L in metres for a robot's chain, NaN otherwise
     * @param s the learner's counters
     * @param learningSeconds the learning's wall time
     * @param exploitationSeconds the exploitation's wall time
     */
    public static Measures measures(double[] errors, double metresPerShare, LearnerStatistics s, double learningSeconds,
            double exploitationSeconds) {
        SampleSummary summary = SampleSummary.of(errors);
        Measures.Builder b = Measures.builder().put("mean_error", summary.mean()).put("median_error", summary.median())
                .put("std_error", summary.std());
        GoalErrorMetrics.put(b, errors, metresPerShare);
        return learner(b, s, learningSeconds, exploitationSeconds);
    }

    private static Measures learner(Measures.Builder b, LearnerStatistics s, double learningSeconds,
            double exploitationSeconds) {
        double[] counters = {s.contextsAlive(), s.endogenousKept(), s.endogenousProposed(), s.meanNeighborhoodSize(),
            s.contextsCreated(), s.contextsDestroyed(), s.extensions(), s.goodPredictions(), s.badPredictions(),
            s.failedFits()};
        return counters(b, counters).put("learning_s", learningSeconds).put("exploitation_s", exploitationSeconds)
                .build();
    }

    /**
     * {@return the task's 2L in metres for a robot's chain (its errors can be told in millimetres),
     *     NaN for a task in length units}
     *
     * @param task a task
     */
    static double metresPerShare(KinematicTask task) {
        return task.lengthsInMetres() ? task.errorScale() : Double.NaN;
    }

    /** {@return a grid builder of the sweep, every axis at its default (the paper's single values)} */
    public static Grid.Builder sweepGrid() {
        return Grid.builder(SWEEP_SCHEMA);
    }

    /**
     * {@return a grid builder of the sweep of a registry's exploitations, every axis at its default}
     *
     * @param methods the registry
     */
    public static Grid.Builder sweepGrid(AnswerMethods methods) {
        return Grid.builder(sweepSchema(methods));
    }

    /**
     * The paper's grid (§4): joints 2, 3, 6, 10, 20, 30; ρ 0.01 and 0.03; k_N 0, 2, ..., 16; the
     * other axes at their defaults (ε 1, endogenous weight 0.1, 1000 learning and 200 exploitation
     * cycles, goals uniform over the area).
     *
     * @return the grid of 108 cells
     */
    public static Grid paperGrid() {
        return paperGrid(AnswerMethods.builtIn());
    }

    private static Grid paperGrid(AnswerMethods methods) {
        return sweepGrid(methods).values(ArmAxes.JOINTS, List.of(2, 3, 6, 10, 20, 30))
                .values(ArmAxes.PRECISION, List.of(0.01, 0.03))
                .values(ArmAxes.NEIGHBORHOOD, Arrays.asList(0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0)).build();
    }

    /**
     * {@return the paper's plan: its grid, {@value #PAPER_EPISODES} episodes per cell from seed 0}
     *
     * @param shard the part to run
     */
    public static Plan paperPlan(ShardSpec shard) {
        return paperPlan(AnswerMethods.builtIn(), shard);
    }

    /**
     * {@return the paper's plan, as {@link #paperPlan(ShardSpec)}, in the sweep of a registry's exploitations}
     *
     * @param methods the registry
     * @param shard the part to run
     */
    public static Plan paperPlan(AnswerMethods methods, ShardSpec shard) {
        return new Plan(paperGrid(methods), new SeedPlan(0, PAPER_EPISODES), shard);
    }

    /**
     * {@return a grid builder of the comparison of the built-in methods with its defaults: joints 2, 3,
     *     6, 10, 20, 30, the methods that need no forward model ({@link AnswerMethods#DEFAULT_METHODS}),
     *     the closed loop's attempt counts {@link #COMPARE_ATTEMPT_COUNTS}, the other axes at their defaults}
     */
    public static Grid.Builder comparisonGrid() {
        return comparisonGrid(AnswerMethods.builtIn());
    }

    /**
     * {@return a grid builder of the comparison of a registry's methods, with the defaults of
     *     {@link #comparisonGrid()}}
     *
     * @param methods the registry
     */
    public static Grid.Builder comparisonGrid(AnswerMethods methods) {
        return Grid.builder(comparisonSchema(methods)).values(ArmAxes.JOINTS, List.of(2, 3, 6, 10, 20, 30))
                .values(methods.axis(), AnswerMethods.DEFAULT_METHODS).values(ArmAxes.ATTEMPTS, COMPARE_ATTEMPT_COUNTS);
    }
}
