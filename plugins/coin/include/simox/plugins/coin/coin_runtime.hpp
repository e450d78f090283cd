#pragma once

#include <simox/plugins/coin/runtime_export.hpp>

#include <mutex>

namespace simox::coin
{

/// Coin's global state (its database, error handlers, the GL glue) is not thread-safe and is
/// shared by everything in the process that uses Coin: the mesh loader, the renderer and
/// CoinVisualization. All of them hold this one lock while they touch Coin.
SIMOX_COIN_RUNTIME_EXPORT std::mutex& coinMutex();

/// SoDB::init() exactly once per process, whichever plugin gets there first (idempotent,
/// thread-safe).
SIMOX_COIN_RUNTIME_EXPORT void initializeCoin();

} // namespace simox::coin
