#pragma once

// Training the maneuver network on curated data files (docs/learning.md, "Training") and exporting the model file
// the learned samplers load. The library behind ompl_dirt_train; it links libtorch, the planning library does not.

#include "ompl_dirt/learning/Dataset.h"
#include "ompl_dirt/learning/ModelFile.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ompl_dirt::training
{
    /// How to train. Every field has its default.
    struct TrainOptions
    {
        NetworkArchitecture architecture = NetworkArchitecture::FC;
        int epochs = 30;             ///< passes over the training split
        int batch = 256;             ///< samples per Adam step
        double learningRate = 1e-3;  ///< Adam's
        std::uint32_t hidden = 128;  ///< hidden units of each head
        double validation = 0.1;     ///< fraction of the samples held out, in [0, 1)
        std::uint64_t seed = 1;      ///< fixes the split, the initial weights and the batches
        int threads = 1;             ///< torch and OpenBLAS threads; one thread makes a seed reproducible
    };

    struct TrainResult
    {
        ManeuverNetworkModel model;  ///< the weights of the epoch with the best validation loss (else the last)
        std::vector<double> trainLoss, validationLoss, freeRunningLoss;  ///< per epoch; empty validation if none
        std::vector<double> freeRunningHeadLoss;  ///< of the exported epoch, per head (validation split)
        int exportedEpoch = 0;
        std::size_t trainSamples = 0, validationSamples = 0;
        double seconds = 0;
    };

    /// One finished batch of training.
    struct BatchProgress
    {
        int epoch = 0, epochs = 0;           ///< epoch counts from 1
        std::size_t batch = 0, batches = 0;  ///< batches done in the epoch, of batches per epoch
        double epochSeconds = 0;             ///< since the epoch started
        double fractionOfAll = 0;            ///< of the whole training run, 0 to 1
        double seconds = 0;                  ///< since training started
    };

    /// What a caller sees of a run while it goes; both callbacks may be empty.
    struct TrainObserver
    {
        std::function<void(const BatchProgress &)> batchDone;
        /// A line for the log: the data read, each epoch's losses, the export check, the summary.
        std::function<void(const std::string &)> line;
    };

    /// Trains on `data`: split, normalise from the training split, Adam on the MSE of the teacher-forced heads
    /// in normalised output units; deterministic for a seed with one thread. Throws std::runtime_error for fewer
    /// than 2 samples.
    TrainResult train(const Dataset &data, const TrainOptions &options, const TrainObserver &observer = {});

    /// Reads the data files (DatasetError when one cannot be used), trains, checks the exported model's Eigen
    /// forward against libtorch on held-out samples (std::runtime_error beyond 1e-5), and saves the model file
    /// `out` (ModelFileError) with `provenance` and a summary of the run among its comments.
    TrainResult trainModelFile(const std::vector<std::string> &data, const std::string &out,
                               const TrainOptions &options, const std::string &provenance,
                               const TrainObserver &observer = {});
}  // namespace ompl_dirt::training
