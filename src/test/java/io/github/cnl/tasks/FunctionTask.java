package io.github.cnl.tasks;

import java.util.ArrayList;
import java.util.List;
import java.util.function.ToDoubleFunction;
import java.util.random.RandomGenerator;

/**
 * A task defined outside the library, to test the seam: learn m functions of n inputs drawn
 * uniformly in [0, 1]^n. A sample and a goal are both the n inputs; the query gives them all; the
 * error of an answer is its mean absolute error over the outputs.
 */
final class FunctionTask implements LearningTask {

    private final int inputs;
    private final List<ToDoubleFunction<double[]>> functions;

    FunctionTask(int inputs, List<ToDoubleFunction<double[]>> functions) {
        this.inputs = inputs;
        this.functions = List.copyOf(functions);
    }

    double truth(int output, double[] x) {
        return functions.get(output).applyAsDouble(x);
    }

    @Override
    public int perceptions() {
        return inputs;
    }

    @Override
    public int outputs() {
        return functions.size();
    }

    @Override
    public List<String> perceptionNames() {
        List<String> names = new ArrayList<>();
        for (int i = 0; i < inputs; i++) {
            names.add("x" + i);
        }
        return names;
    }

    @Override
    public List<String> outputNames() {
        List<String> names = new ArrayList<>();
        for (int k = 0; k < functions.size(); k++) {
            names.add("f" + k);
        }
        return names;
    }

    @Override
    public int sampleLength() {
        return inputs;
    }

    @Override
    public double[] perceptions(double[] sample) {
        return sample.clone();
    }

    @Override
    public double[] outputs(double[] sample) {
        double[] o = new double[functions.size()];
        for (int k = 0; k < o.length; k++) {
            o[k] = truth(k, sample);
        }
        return o;
    }

    @Override
    public VectorSource exploration(RandomGenerator rng) {
        return () -> uniform(rng);
    }

    @Override
    public int goalLength() {
        return inputs;
    }

    @Override
    public VectorSource goals(RandomGenerator rng) {
        return () -> uniform(rng);
    }

    private double[] uniform(RandomGenerator rng) {
        double[] x = new double[inputs];
        for (int i = 0; i < inputs; i++) {
            x[i] = rng.nextDouble();
        }
        return x;
    }

    @Override
    public boolean reachable(double[] goal) {
        if (goal.length != inputs) {
            return false;
        }
        for (double v : goal) {
            if (!(v >= 0 && v <= 1)) {
                return false;
            }
        }
        return true;
    }

    @Override
    public Query query(double[] goal) {
        int[] all = new int[inputs];
        for (int i = 0; i < inputs; i++) {
            all[i] = i;
        }
        return new Query(all, goal);
    }

    @Override
    public double error(double[] goal, Answer answer) {
        double sum = 0;
        for (int k = 0; k < functions.size(); k++) {
            sum += Math.abs(answer.output(k) - truth(k, goal));
        }
        return sum / functions.size();
    }

    @Override
    public TaskDescription description() {
        return TaskDescription.of("task", "function", "inputs", Integer.toString(inputs));
    }
}
